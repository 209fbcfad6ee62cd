#include "propopt/studies/paper/figure5_band.hpp"

#include <algorithm>
#include <cmath>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/studies/sweep/landscape.hpp"
#include "propopt/studies/sweep/sweep.hpp"

namespace propopt {

std::vector<ComputedFigure5> figure5_from_sweep(const SweepResult& sweep, double beta75_deg) {
  std::vector<ComputedFigure5> out;
  for (double J : sweep.spec.J) {
    ComputedFigure5 f{J, std::nan(""), INFINITY, -INFINITY};
    for (const auto& row : sweep.rows) {
      if (row.J != J || row.beta75_deg != beta75_deg) continue;
      ++f.points;
      if (!row.converged) {  // diverged or not converged: left out, and counted
        ++f.failed;
        continue;
      }
      f.metal_CT = row.metal.CT;
      f.composite_CT_min = std::min(f.composite_CT_min, row.composite.CT);
      f.composite_CT_max = std::max(f.composite_CT_max, row.composite.CT);
    }
    out.push_back(f);
  }
  return out;
}

std::vector<ComputedFigure5> figure5_band(const Case& c, int threads) {
  return figure5_band(CoupledAnalysis(c), threads);
}

SweepSpec figure5_sweep_spec(std::vector<double> beta75_deg, int threads) {
  SweepSpec spec;
  spec.theta_deg = GridAxis{ranges::ply_angle_deg.lo, ranges::ply_angle_deg.hi, kFigure5ThetaPoints}.values();
  spec.J = {0.45, 0.5, 0.55};
  spec.beta75_deg = std::move(beta75_deg);
  spec.threads = threads;
  return spec;
}

std::vector<ComputedFigure5> figure5_band(const CoupledAnalysis& analysis, int threads) {
  // keep_going off: a failed point throws
  return figure5_from_sweep(run_sweep(analysis, figure5_sweep_spec({kFigure5Beta75Deg}, threads)), kFigure5Beta75Deg);
}

CalibrationResult calibrate_to_figure5_band(const OptimizationCase& base, const CalibrationParameter& parameter,
                                            const PaperTables& paper, int threads) {
  struct BandEnd {
    double J;
    bool max;
    double published;
  };
  std::vector<BandEnd> ends;
  for (const PaperRow* r : paper.figure5())
    if (r->objective.find("composite") != std::string::npos && r->optimum)
      ends.push_back({r->J, r->objective.find("max") != std::string::npos, *r->optimum});
  if (ends.empty()) throw InputError("paper-tables.csv has no Fig. 5 composite C_T band to fit");
  const ResidualFunction residuals = [&](std::span<const double> p) {
    std::vector<ComputedFigure5> band;
    try {
      band = figure5_band(case_with(base.analysis_case, {parameter}, p), threads);
    } catch (const AnalysisError&) {
      // A trial value beyond the blade's divergence: not a number; the fit rejects the step.
      return std::vector<double>(ends.size(), std::nan(""));
    }
    std::vector<double> r;
    for (const auto& e : ends)
      for (const auto& f : band)
        if (std::abs(f.J - e.J) < 1e-9) r.push_back((e.max ? f.composite_CT_max : f.composite_CT_min) / e.published - 1.0);
    return r;
  };
  CalibrationResult result;
  const double start = number_setting(base.analysis_case, parameter.key);
  result.fit = fit_least_squares(residuals, {start}, {parameter.lower}, {parameter.upper});
  result.calibrated = with_setting(base, {parameter.key, result.fit.parameters[0]});
  result.values.push_back({parameter.key, start, result.fit.parameters[0]});
  return result;
}

}  // namespace propopt
