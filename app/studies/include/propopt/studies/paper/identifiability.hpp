// Identifiability of a calibration: which fitted setting also moves the ply-angle effect, and how
// well the fit targets pin that effect down. Local, linear: from the derivatives of the fit
// residuals (relative misfits of the targets) and of the effects (% changes of the optimizations)
// with respect to the fitted settings, each setting scaled by a step the caller chooses (so that
// the columns are comparable). The weakest direction of the fit (the right singular vector of the
// residual Jacobian with the smallest singular value) is the combination of settings the targets
// hardly see; an effect that changes much along it is not determined by the targets.
#pragma once

#include <string>
#include <vector>

namespace propopt {

struct IdentifiabilityInput {
  std::vector<std::string> parameters;                 // fitted settings
  std::vector<std::vector<double>> residual_jacobian;  // [target][parameter]: d residual per scaled step
  std::vector<std::string> effects;                    // e.g. "Table 2 max C_T % change"
  std::vector<std::vector<double>> effect_jacobian;    // [effect][parameter]: d effect per scaled step
};

struct IdentifiabilityResult {
  std::vector<double> singular_values;                 // of the residual Jacobian, largest first
  std::vector<double> weakest_direction;               // unit vector over the parameters
  // Change of each effect along the weakest direction per unit change of the residual norm
  // (|d effect . v| / s_min): large = the targets do not determine the effect.
  std::vector<double> effect_per_residual;
  // Per effect, the parameter whose scaled step moves it most (index into parameters).
  std::vector<int> dominant_parameter;
};

// Throws std::invalid_argument for inconsistent sizes.
IdentifiabilityResult analyse_identifiability(const IdentifiabilityInput& in);

}  // namespace propopt
