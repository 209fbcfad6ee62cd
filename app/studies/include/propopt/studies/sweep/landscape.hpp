// The objective landscape of the two-variable laminate [0/90/theta1/theta2]s: C_T, C_P and eta on a
// grid over the whole square -90..90 x -90..90 (one coupled analysis per point serves all three
// objectives), the best grid point of an objective (the oracle the optimizer is checked against),
// and the map with the optimizer's path drawn on it.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "propopt/plot/plot.hpp"
#include "propopt/studies/optimize/optimize_objective.hpp"

namespace propopt {

// The coupled analysis seen as a function of the laminate's free ply angles (degrees). Throws
// AnalysisError when the analysis fails.
using PlyEvaluator = std::function<PropellerCoefficients(std::span<const double> variables_deg)>;

// `points` equally spaced values from lower to upper, both included (points >= 2).
struct GridAxis {
  double lower = -90.0, upper = 90.0;
  int points = 25;
  double at(int i) const;
  std::vector<double> values() const;
};

struct Landscape {
  std::vector<double> theta1, theta2;        // axes (deg); theta2 has one value for a 1-D line
  std::vector<PropellerCoefficients> values; // values[j * theta1.size() + i] at (theta1[i], theta2[j])
  std::vector<bool> failed;                  // analysis failed at that point (values are NaN there)
  std::size_t analyses = 0;                  // analyses made (the +90 end is a copy of -90)
  std::size_t failures() const;
  const PropellerCoefficients& at(std::size_t i, std::size_t j) const { return values[j * theta1.size() + i]; }
};

// Every grid point of the square (or, with one variable, of the line), in parallel; a point whose
// analysis fails is marked, not dropped (its values are NaN and it is counted in failures()).
Landscape compute_landscape(const PlyEvaluator& evaluate, const GridAxis& axis1, const std::optional<GridAxis>& axis2,
                            int threads);

// One laminate at several operating points: the coefficients at each point, or nullopt where that
// point's analysis failed. Lets one grid point factor its plate once for all of them.
using PlyEvaluatorAtPoints =
    std::function<std::vector<std::optional<PropellerCoefficients>>(std::span<const double> variables_deg)>;

// The grid's points k = j * axis1.points + i at (axis1[i], axis2[j]) (axis2 absent: a line). Calls
// evaluate(k, x) in parallel for every point whose laminate is not already another's: theta = +90
// and -90 are the same ply, so an axis over -90..90 computes its -90 end only (the paper's Fig. 5
// counts 24 runs for 25 angles the same way). Returns, for every k, the point whose value it takes.
std::vector<std::size_t> for_each_grid_laminate(const GridAxis& axis1, const std::optional<GridAxis>& axis2, int threads,
                                                const std::function<void(std::size_t k, std::span<const double> x)>& evaluate);

// The landscapes of one laminate at `points` operating points over the same grid (Tables 2 and 3
// share [0/90/theta1/theta2]s): result[p] is, bit for bit, compute_landscape at operating point p.
std::vector<Landscape> compute_landscapes(const PlyEvaluatorAtPoints& evaluate, std::size_t points,
                                          const GridAxis& axis1, const std::optional<GridAxis>& axis2, int threads);

struct GridPoint {
  std::vector<double> x_deg;  // theta1 (, theta2)
  double quantity = 0.0;      // C_T, C_P or eta there
};

// The best grid point for an objective (largest C_T/eta, smallest C_P); failed points are skipped.
// Throws AnalysisError when every point failed.
GridPoint best_on_grid(const Landscape& landscape, Objective objective);

// The map of one objective over a two-variable landscape with a path on top (CONMIN's iterates) and
// markers (the published optimum, the best grid point). Writes <png>.dat/.gp and the PNG.
struct LandscapeMarker {
  std::string label;
  double theta1 = 0.0, theta2 = 0.0;
  std::string style = "points pt 7 ps 2";  // gnuplot "with" style
};
plot::Result plot_landscape(const Landscape& landscape, Objective objective, const std::string& title,
                            const std::vector<std::vector<double>>& path_deg,
                            const std::vector<LandscapeMarker>& markers, const std::filesystem::path& png);

}  // namespace propopt
