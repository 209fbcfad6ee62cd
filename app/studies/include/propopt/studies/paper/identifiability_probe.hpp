// The derivatives the identifiability analysis needs, measured on the coupled analysis around a
// calibrated case: of the fit residuals (the metal blade's C_T and C_P against the paper's, relative)
// and of the ply-angle effects (the % change of each optimization at its optimum angles, angles
// held) with respect to each fitted setting, by a forward step of that setting (5 % of a scale
// setting, 0.5 deg of the datum offset). Cost: one metal analysis per target and one composite plus
// one metal analysis per optimization, per fitted setting.
#pragma once

#include <string>
#include <vector>

#include "propopt/studies/optimize/evaluation_memo.hpp"
#include "propopt/studies/optimize/optimize_case.hpp"
#include "propopt/studies/paper/calibration.hpp"
#include "propopt/studies/paper/identifiability.hpp"
#include "propopt/studies/paper/reproduce.hpp"

namespace propopt {

struct ProbedEffect {
  std::string label;                 // "Table 2 max C_T % change"
  TableCase spec;
  std::vector<double> optimum_deg;   // held while the settings move
};

// The step a probe takes in a fitted setting (the unit of the Jacobians' columns).
double probe_step(const CalibrationParameter& parameter, double value);

// Throws AnalysisError if an analysis fails at a probed setting. `analysis` is the fitted case's
// (the reproduction has built it already); the probed cases get their own. `memo`, if given, holds
// the analyses already run on `analysis` (the optimizations' optima are among them).
IdentifiabilityInput probe_identifiability(const OptimizationCase& fitted, const CoupledAnalysis& analysis,
                                           const std::vector<CalibrationParameter>& parameters,
                                           const std::vector<CalibrationTarget>& targets,
                                           const std::vector<ProbedEffect>& effects, EvaluationMemo* memo = nullptr);

}  // namespace propopt
