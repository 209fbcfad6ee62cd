#include "conmin_lab/gradient_check.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "conmin_lab/verdict.hpp"
#include "propopt/base/errors.hpp"
#include "propopt/common/number_text.hpp"
#include "propopt/common/output_text.hpp"

namespace propopt {

bool GradientCheck::passed() const {
  return std::all_of(points.begin(), points.end(), [](const auto& p) { return p.worst.empty(); });
}

std::string GradientCheck::text(const ConminProblem& p) const {
  propopt_common::OutputText out;
  char buf[160];
  out << "gradient check: supplied expressions against central differences (relative error |a - c| / max(1, |c|), "
         "tolerance "
      << tolerance << ")\n";
  for (const auto& pt : points) {
    out << "  " << pt.where << ": largest error " << propopt_common::formatted(pt.largest_error, propopt_common::significant(3))
        << (pt.worst.empty() ? ": ok\n" : ": WRONG\n");
    for (const auto& m : pt.worst) {
      const std::string fn = m.function < 0 ? "objective" : "constraint " + std::to_string(m.function + 1);
      std::snprintf(buf, sizeof buf, ": supplied %.6g, central difference %.6g, error %.3g\n", m.supplied, m.central,
                    m.error);
      out << "    d(" << fn << ")/d" << p.variable_names[static_cast<std::size_t>(m.variable)] << buf;
    }
  }
  return out.str();
}

GradientCheck check_gradients(const ConminProblem& problem, const std::vector<std::vector<double>>& points,
                              const std::vector<std::string>& names, double tolerance) {
  if (!problem.has_any_gradient())
    throw InputError("--check-gradients: " + problem.source.string() +
                     " supplies no gradient expression (objective.gradient, constraints[].gradient) to check");
  GradientCheck check;
  check.tolerance = tolerance;
  for (std::size_t k = 0; k < points.size(); ++k) {
    GradientCheckPoint pt;
    pt.where = names[k];
    pt.x = points[k];
    conmin::PointDerivatives central, supplied;
    try {
      supplied = derivatives_at(problem, pt.x, &central);
    } catch (const std::runtime_error& e) {
      throw AnalysisError("--check-gradients at the " + pt.where + ": " + e.what());
    }
    const SuppliedGradients given = supplied_gradients(problem, supplied);
    const auto all = conmin::compare_gradients(given.df, given.dg, central.df, central.dg, 0.0, 1);
    pt.largest_error = all.empty() ? 0.0 : all.front().error;
    pt.worst = conmin::compare_gradients(given.df, given.dg, central.df, central.dg, tolerance, 5);
    check.points.push_back(std::move(pt));
  }
  return check;
}

}  // namespace propopt
