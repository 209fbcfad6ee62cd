// The score of a variant: the Table 1-3 numbers it was not fitted to, each within tolerance of the
// published one or not (angles within 3 deg, values within 3 %). Left out: the numbers its fit
// targets determine (variants.hpp determined_numbers) and every number of a row without a
// significant optimum (significance.hpp). The % changes are shown side by side, never scored:
// they follow from the optimum and initial values.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "propopt/studies/paper/comparison.hpp"
#include "propopt/studies/paper/variants.hpp"

namespace propopt {

struct ScoreTolerances {
  double angle_deg = 3.0;     // |theta - theta_paper| (modulo 180 deg: theta and theta + 180 are one ply)
  double relative = 0.03;     // |value / value_paper - 1|
};

struct ScoredNumber {
  std::string table, objective, quantity;
  double published = 0.0, computed = 0.0;
  double error = 0.0;         // deg for angles, relative for values
  bool within = false;
  bool scored = false;
  std::string left_out;       // why it is not scored ("fit target", "no significant optimum")
};

struct VariantScore {
  std::string variant;
  int within = 0, total = 0;  // over the scored numbers
  std::vector<ScoredNumber> numbers;
  double fraction() const { return total > 0 ? static_cast<double>(within) / total : 0.0; }
};

// The angle between two ply angles, in [0, 90]: a ply at theta and at theta +- 180 is the same ply.
double ply_angle_distance_deg(double a_deg, double b_deg);

// Scores the Table 1-3 rows of `rows` (fig5 rows are ignored). `insignificant` holds the
// (table, objective) pairs without a significant optimum.
VariantScore score_variant(const std::string& variant, const std::vector<ComparisonRow>& rows,
                           const std::vector<DeterminedNumber>& determined,
                           const std::set<std::pair<std::string, std::string>>& insignificant,
                           const ScoreTolerances& tolerances = {});

// Best first: larger fraction within tolerance, then more numbers within, then the given order.
std::vector<const VariantScore*> rank_variants(const std::vector<VariantScore>& scores);

// "Table 1 min C_P (no better than the metal blade); ...": the optimizations the score leaves out
// and why (the numbers the fit targets determine are not listed: fit_targets names them).
std::string left_out_text(const VariantScore& score);

}  // namespace propopt
