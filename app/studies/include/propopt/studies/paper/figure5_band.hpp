// The flexibility target: Fig. 5's composite C_T band (the minimum and maximum of C_T over the
// theta sweep of [0/90/theta]s at J = 0.45, 0.5, 0.55, beta75 = 15 deg) is the one published
// result that measures how much the blade twists without being an optimization result. This fits
// ONE setting that sets the blade's flexibility (e.g. structure.thickness_scale) to it, the rest of
// the case held (chord and drag already fitted to the metal values): least squares on the relative
// differences of the six band ends.
#pragma once

#include <vector>

#include "propopt/case_formats/comparison_paper.hpp"
#include "propopt/studies/optimize/optimize_case.hpp"
#include "propopt/studies/paper/calibration.hpp"
#include "propopt/studies/paper/comparison.hpp"
#include "propopt/studies/sweep/sweep.hpp"

namespace propopt {

// Fig. 5's blade angle (the paper's Fig. 5 is drawn at beta75 = 15 deg).
inline constexpr double kFigure5Beta75Deg = 15.0;

// The sweep of Figs. 5-7: [0/90/theta]s over the 25-point theta grid at J = 0.45, 0.5, 0.55 and the
// given blade angles (keep_going off).
SweepSpec figure5_sweep_spec(std::vector<double> beta75_deg, int threads);

// Fig. 5's statements from a sweep: per J, the metal C_T and the composite C_T's range over the
// converged points at beta75 (deg), with the points that did not converge counted (points, failed).
std::vector<ComputedFigure5> figure5_from_sweep(const SweepResult& sweep, double beta75_deg);

// The band of our model at the paper's Fig. 5 points, 7.5 deg steps as the paper's 24 runs; a J
// with a failed sweep point throws AnalysisError (a band with a hole is not a number).
std::vector<ComputedFigure5> figure5_band(const Case& c, int threads);
// The same on an analysis already built for the case (the sensitivity study shares one).
std::vector<ComputedFigure5> figure5_band(const CoupledAnalysis& analysis, int threads);

// Fits `parameter` to the paper's composite band. Throws InputError when the paper has no band.
CalibrationResult calibrate_to_figure5_band(const OptimizationCase& base, const CalibrationParameter& parameter,
                                            const PaperTables& paper, int threads);

}  // namespace propopt
