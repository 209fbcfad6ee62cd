// Calibration, in the open: the proxy propeller (Navy 5868-9) is not the paper's "4102", so its
// metallic C_T and C_P at the paper's two reference points (J = 0.5, beta75 = 15; J = 0.8,
// beta75 = 25) differ from the paper's initial values. This fits at most a few NAMED settings of the
// case file (e.g. propeller.chord_scale) to those metallic values only (never to the optima), by
// least squares on the relative differences. The optimum angles and percent changes are then
// predictions of the calibrated model.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "propopt/case_formats/comparison_paper.hpp"
#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/coupling/case.hpp"
#include "propopt/studies/optimize/optimize_case.hpp"
#include "propopt/studies/optimize/optimize_objective.hpp"
#include "propopt/studies/paper/calibration_fit.hpp"

namespace propopt {

// A case-file setting the fit may change, by its key path ("propeller.chord_scale").
struct CalibrationParameter {
  std::string key;          // dotted key path in the case file (case_settings.hpp)
  double lower = 0.0, upper = 0.0;
};

// The named settings the calibration knows, with their bounds: chord_scale (propeller.chord_scale,
// 0.2..3), cd_scale (airfoil.cd_scale, 0.2..5), rpm (operating.rpm, 200..5000).
CalibrationParameter calibration_parameter(const std::string& name);  // throws InputError

// A metallic reference value of the paper: C_T and C_P of the metal blade at an operating point.
struct CalibrationTarget {
  std::string label;        // "Table 2 (J = 0.5, beta75 = 15)"
  OperatingCondition op{0.0, 0.0};
  double CT = 0.0, CP = 0.0;
  bool fit_CP = true;       // false: the paper gives this state's C_T only (Fig. 5's metal C_T)
};

// The paper's two metallic reference states, read from the tables: Table 2's initial values at its
// J and beta, Table 3's at its J and beta (Table 1 repeats Table 3's).
std::vector<CalibrationTarget> paper_metal_targets(const PaperTables& paper);

// Fig. 5's metallic C_T (beta75 = 15 deg) at each J that is not already one of the reference
// states above (J = 0.5 repeats Table 2's initial C_T, the same number): C_T only (fit_CP false).
// Together with the Tables' initial values they say how the metal blade's thrust falls with J.
std::vector<CalibrationTarget> paper_figure5_metal_targets(const PaperTables& paper);

struct CalibratedValue {
  std::string key;
  double before = 0.0, after = 0.0;
};
struct TargetCheck {
  CalibrationTarget target;
  PropellerCoefficients before, after;  // metal blade, uncalibrated and calibrated
};

struct CalibrationResult {
  std::vector<CalibratedValue> values;
  std::vector<TargetCheck> checks;
  FitResult fit;
  OptimizationCase calibrated;          // the case with the fitted values set (and recorded in its JSON)
};

// Fits `parameters` so that the metal blade's C_T and C_P match the targets (relative residuals
// C/C_paper - 1). Throws InputError for an unknown key, AnalysisError if the metal analysis fails.
CalibrationResult calibrate(const OptimizationCase& base, const std::vector<CalibrationParameter>& parameters,
                            const std::vector<CalibrationTarget>& targets);

// The metal blade's coefficients at each target, and the fit's residuals C/C_paper - 1 from them
// (C_T then, where fit_CP, C_P per target).
std::vector<PropellerCoefficients> metal_at(const CoupledAnalysis& analysis, const std::vector<CalibrationTarget>& targets);
std::vector<double> metal_residuals(const std::vector<PropellerCoefficients>& metal,
                                    const std::vector<CalibrationTarget>& targets);

// The case with `values[i]` set for parameters[i] (typed edits, re-validated).
Case case_with(const Case& base, const std::vector<CalibrationParameter>& parameters, std::span<const double> values);

}  // namespace propopt
