#include "propopt/studies/paper/variant_score.hpp"

#include <algorithm>
#include <cmath>

namespace propopt {

double ply_angle_distance_deg(double a_deg, double b_deg) {
  const double d = std::fmod(std::abs(a_deg - b_deg), 180.0);
  return std::min(d, 180.0 - d);
}

VariantScore score_variant(const std::string& variant, const std::vector<ComparisonRow>& rows,
                           const std::vector<DeterminedNumber>& determined,
                           const std::set<std::pair<std::string, std::string>>& insignificant,
                           const ScoreTolerances& tol) {
  VariantScore score;
  score.variant = variant;
  for (const auto& r : rows) {
    if (r.variant != variant || r.table == "fig5") continue;
    ScoredNumber n{r.table, r.objective, r.quantity, r.published, r.computed, 0.0, false, false, ""};
    const bool angle = r.quantity.rfind("theta", 0) == 0;
    n.error = angle ? ply_angle_distance_deg(r.computed, r.published)
                    : std::abs(r.computed / r.published - 1.0);
    n.within = std::isfinite(n.error) && n.error <= (angle ? tol.angle_deg : tol.relative);
    const bool fitted = std::any_of(determined.begin(), determined.end(), [&](const DeterminedNumber& d) {
      return d.table == r.table && d.objective == r.objective && d.quantity == r.quantity;
    });
    if (fitted)
      n.left_out = "determined by the fit targets";
    else if (insignificant.count({r.table, r.objective}))
      n.left_out = r.label.empty() || r.label == "significant" ? "no significant optimum" : r.label;  // why: its label
    n.scored = n.left_out.empty();
    if (n.scored) {
      ++score.total;
      if (n.within) ++score.within;
    }
    score.numbers.push_back(n);
  }
  return score;
}

std::string left_out_text(const VariantScore& score) {
  std::string out;
  std::set<std::string> said;
  for (const auto& n : score.numbers) {
    if (n.scored || n.left_out == "determined by the fit targets") continue;
    const std::string item = "Table " + n.table + " " + n.objective + " (" + n.left_out + ")";
    if (said.insert(item).second) out += (out.empty() ? "" : "; ") + item;
  }
  return out;
}

std::vector<const VariantScore*> rank_variants(const std::vector<VariantScore>& scores) {
  std::vector<const VariantScore*> order;
  for (const auto& s : scores) order.push_back(&s);
  std::stable_sort(order.begin(), order.end(), [](const VariantScore* a, const VariantScore* b) {
    if (a->fraction() != b->fraction()) return a->fraction() > b->fraction();
    return a->within > b->within;
  });
  return order;
}

}  // namespace propopt
