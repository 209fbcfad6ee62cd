#include "propopt/studies/search/search_scores.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "propopt/studies/paper/comparison.hpp"

namespace propopt {
namespace {

Objective objective_named(const std::string& name) {
  for (Objective o : kAllObjectives)
    if (paper_name(o) == name) return o;
  throw std::logic_error("unknown objective " + name);
}

bool listed(const std::vector<std::string>& tables, const std::string& t) {
  return std::find(tables.begin(), tables.end(), t) != tables.end();
}

}  // namespace

bool value_equivalent(bool maximize, double best, double at_published, double threshold) {
  if (!std::isfinite(best) || !std::isfinite(at_published) || !std::isfinite(threshold)) return false;
  const double shortfall = maximize ? best - at_published : at_published - best;
  return shortfall <= threshold;
}

std::vector<DeterminedNumber> search_determined_numbers(const SearchSpace& space, const PaperTables& paper,
                                                        double table1_beta75_deg) {
  VariantDefinition def;
  for (const auto& stage : space.fit)
    if (stage.target != SearchTarget::figure5_band) def.targets = FitTargets::metal_values;
  return determined_numbers(def, paper, table1_beta75_deg);
}

CombinationScore score_combination(const CombinationRecord& record, const PaperTables& paper, int draw,
                                   const std::vector<DeterminedNumber>& determined, const ScoreTolerances& tol) {
  CombinationScore score;
  if (!record.ok()) return score;
  std::vector<ComputedOptimization> computed;
  std::set<std::pair<std::string, std::string>> flat;
  for (const auto& r : record.runs) {
    computed.push_back({r.table, objective_named(r.objective), r.theta_deg, r.optimum, r.initial});
    if (!r.significant) flat.insert({r.table, r.objective});
  }
  const VariantScore vs = score_variant("search", compare_with_paper("search", paper, computed, {}), determined, flat, tol);
  score.numbers = vs.numbers;
  score.within = vs.within;
  score.total = vs.total;
  for (const auto& r : record.runs) {
    const PaperRow& row = paper.optimization(r.table, r.objective);
    ValueEquivalence v{r.table, r.objective, r.significant && row.theta1_deg.has_value(), false};
    const double at = draw < 0 ? r.at_published : r.at_draws.at(static_cast<std::size_t>(draw));
    v.within = v.scored && value_equivalent(is_maximized(objective_named(r.objective)), r.best, at, r.threshold);
    if (v.scored) {
      ++score.value_total;
      score.value_within += v.within;
    }
    score.optima.push_back(v);
  }
  return score;
}

Tally tally(const CombinationScore& s, const std::vector<std::string>& tables, bool in, bool value_equivalent_score) {
  Tally t;
  if (value_equivalent_score) {
    for (const auto& o : s.optima)
      if (o.scored && listed(tables, o.table) == in) {
        ++t.total;
        t.within += o.within;
      }
    return t;
  }
  for (const auto& n : s.numbers)
    if (n.scored && listed(tables, n.table) == in) {
      ++t.total;
      t.within += n.within;
    }
  return t;
}

}  // namespace propopt
