#include "propopt/studies/paper/comparison.hpp"
#include "propopt/common/number_text.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace propopt {
namespace {

using propopt_common::formatted;
// comparison.csv: 10 significant digits (printf's "nan" where a value is missing).
constexpr auto kComparisonDigits = propopt_common::significant(10);

void add_optimization_rows(const std::string& variant, const PaperRow& published,
                           const ComputedOptimization& computed, std::vector<ComparisonRow>& rows) {
  const std::string objective(paper_name(computed.objective));
  auto add = [&](const std::string& quantity, const std::optional<double>& paper_value, double ours) {
    if (!paper_value) return;
    rows.push_back({variant, computed.table, objective, quantity, *paper_value, ours, "", "", 0});
  };
  const std::size_t n = computed.optimum_deg.size();
  if (published.theta1_deg && n < 1) throw std::logic_error("table " + computed.table + " needs theta1");
  if (published.theta2_deg && n < 2) throw std::logic_error("table " + computed.table + " needs theta2");
  if (n >= 1) add("theta1_deg", published.theta1_deg, computed.optimum_deg[0]);
  if (n >= 2) add("theta2_deg", published.theta2_deg, computed.optimum_deg[1]);
  add("optimum", published.optimum, computed.optimum);
  add("initial", published.initial, computed.initial);
}

const ComputedFigure5* figure5_at(const std::vector<ComputedFigure5>& figure5, double J) {
  for (const auto& f : figure5)
    if (std::abs(f.J - J) < 1e-9) return &f;
  return nullptr;
}

}  // namespace

std::string figure5_quantity(double J) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "CT_J%g", J);
  return buf;
}

std::vector<ComparisonRow> compare_with_paper(const std::string& variant, const PaperTables& paper,
                                              const std::vector<ComputedOptimization>& optimizations,
                                              const std::vector<ComputedFigure5>& figure5) {
  std::vector<ComparisonRow> rows;
  for (const auto& computed : optimizations)
    add_optimization_rows(variant, paper.optimization(computed.table, std::string(paper_name(computed.objective))),
                          computed, rows);
  if (figure5.empty()) return rows;
  for (const PaperRow* row : paper.figure5()) {
    const ComputedFigure5* ours = figure5_at(figure5, row->J);
    if (!ours) throw std::logic_error("no Fig. 5 result at J = " + formatted(row->J, kComparisonDigits));
    // "metallic C_T" rows carry the value in initial_value, the composite range rows in optimum_value.
    const bool metallic = row->objective.find("metallic") != std::string::npos;
    const bool range_min = row->objective.find("min") != std::string::npos;
    const std::optional<double> published = metallic ? row->initial : row->optimum;
    if (!published) continue;
    const double computed = metallic ? ours->metal_CT : range_min ? ours->composite_CT_min : ours->composite_CT_max;
    rows.push_back({variant, "fig5", row->objective, figure5_quantity(row->J), *published, computed, "", "",
                    metallic ? 0 : ours->failed});
  }
  return rows;
}

std::string comparison_csv(const std::vector<ComparisonRow>& rows) {
  std::string out = "variant,table,objective,quantity,published,computed,difference,significant,label,failed_analyses\n";
  for (const auto& r : rows)
    out += r.variant + ',' + r.table + ',' + r.objective + ',' + r.quantity + ',' +
           formatted(r.published, kComparisonDigits) + ',' + formatted(r.computed, kComparisonDigits) + ',' +
           formatted(r.difference(), kComparisonDigits) + ',' + r.significant + ',' + r.label + ',' +
           std::to_string(r.failed_analyses) + '\n';
  return out;
}

}  // namespace propopt
