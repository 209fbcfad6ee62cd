// The side-by-side comparison of the paper's numbers with ours: one row per published number and
// variant (results/comparison.csv, columns variant,table,objective,quantity,published,computed,difference,significant,
// label,failed_analyses: label says why a row is not significant, "flat" or "no better than the metal blade"
// (significance.hpp); failed_analyses counts the diverged or failed analyses behind the row's number: the
// sweep points left out of a Fig. 5 band, the failed points of a table's landscape).
#pragma once

#include <string>
#include <vector>

#include "propopt/case_formats/comparison_paper.hpp"
#include "propopt/studies/optimize/optimize_objective.hpp"

namespace propopt {

// What one of our optimizations produced, in the terms of the paper's tables.
struct ComputedOptimization {
  std::string table;                 // "1", "2", "3"
  Objective objective;
  std::vector<double> optimum_deg;   // theta1 (, theta2)
  double optimum = 0.0;              // C_T, C_P or eta at our optimum
  double initial = 0.0;              // the same quantity of the metallic blade (the paper's "initial")
};

// What our Fig. 5 sweep says at one advance ratio (beta 15).
struct ComputedFigure5 {
  double J = 0.0;
  double metal_CT = 0.0;
  double composite_CT_min = 0.0, composite_CT_max = 0.0;
  int points = 0;   // sweep points at this J (and beta75)
  int failed = 0;   // of those, diverged or not converged: left out of the band
};

struct ComparisonRow {
  std::string variant;   // "proxy" or "calibrated"
  std::string table;     // "1", "2", "3", "fig5"
  std::string objective; // "max C_T", ... (fig5: the statement, e.g. "metallic C_T")
  std::string quantity;  // theta1_deg, theta2_deg, optimum, initial (fig5: CT_J0.45, ...)
  double published = 0.0;
  double computed = 0.0;
  std::string significant;  // "yes" / "no" (no significant optimum, significance.hpp); empty for fig5
  std::string label;        // Significance::label() ("significant", "flat", ...); empty for fig5
  int failed_analyses = 0;  // diverged or failed analyses behind the number (see the file's header)
  double difference() const { return computed - published; }
};

// The rows of Tables 1-3 (theta1_deg[, theta2_deg], optimum, initial per objective: 33 rows when
// all nine optimizations are given) followed by the Fig. 5 rows. Published numbers come from
// `paper`; a published number without a computed counterpart throws std::logic_error.
std::vector<ComparisonRow> compare_with_paper(const std::string& variant, const PaperTables& paper,
                                              const std::vector<ComputedOptimization>& optimizations,
                                              const std::vector<ComputedFigure5>& figure5);

// The CSV text (header + rows, numbers with 10 significant digits).
std::string comparison_csv(const std::vector<ComparisonRow>& rows);

// The Fig. 5 quantity name of an advance ratio: "CT_J0.45".
std::string figure5_quantity(double J);

}  // namespace propopt
