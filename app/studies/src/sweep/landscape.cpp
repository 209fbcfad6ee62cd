#include "propopt/studies/sweep/landscape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "propopt/base/errors.hpp"
#include "propopt/studies/parallel.hpp"

namespace propopt {

double GridAxis::at(int i) const {
  if (points < 2) return lower;
  return lower + (upper - lower) * static_cast<double>(i) / static_cast<double>(points - 1);
}

std::vector<double> GridAxis::values() const {
  std::vector<double> v(static_cast<std::size_t>(std::max(points, 1)));
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = at(static_cast<int>(i));
  return v;
}

std::size_t Landscape::failures() const { return static_cast<std::size_t>(std::count(failed.begin(), failed.end(), true)); }

Landscape compute_landscape(const PlyEvaluator& evaluate, const GridAxis& axis1, const std::optional<GridAxis>& axis2,
                            int threads) {
  const PlyEvaluatorAtPoints at_one_point = [&](std::span<const double> x) {
    std::vector<std::optional<PropellerCoefficients>> value(1);
    try {
      value[0] = evaluate(x);
    } catch (const AnalysisError&) {
    }
    return value;
  };
  return std::move(compute_landscapes(at_one_point, 1, axis1, axis2, threads).front());
}

std::vector<std::size_t> for_each_grid_laminate(const GridAxis& axis1, const std::optional<GridAxis>& axis2, int threads,
                                                const std::function<void(std::size_t k, std::span<const double> x)>& evaluate) {
  const std::vector<double> theta1 = axis1.values();
  const std::vector<double> theta2 = axis2 ? axis2->values() : std::vector<double>(1, 0.0);
  const std::size_t n1 = theta1.size(), count = n1 * theta2.size();
  const bool wrap1 = axis1.lower == -90.0 && axis1.upper == 90.0;
  const bool wrap2 = axis2 && axis2->lower == -90.0 && axis2->upper == 90.0;
  std::vector<std::size_t> source(count);
  for (std::size_t k = 0; k < count; ++k) {
    std::size_t i = k % n1, j = k / n1;
    if (wrap1 && i == n1 - 1) i = 0;
    if (wrap2 && j == theta2.size() - 1) j = 0;
    source[k] = j * n1 + i;
  }
  parallel_for(count, threads, [&](std::size_t k) {
    if (source[k] != k) return;
    std::vector<double> x{theta1[k % n1]};
    if (axis2) x.push_back(theta2[k / n1]);
    evaluate(k, x);
  });
  return source;
}

std::vector<Landscape> compute_landscapes(const PlyEvaluatorAtPoints& evaluate, std::size_t points,
                                          const GridAxis& axis1, const std::optional<GridAxis>& axis2, int threads) {
  if (axis1.points < 2 || (axis2 && axis2->points < 2))
    throw InputError("landscape grid: points per axis must be >= 2");
  Landscape grid;
  grid.theta1 = axis1.values();
  grid.theta2 = axis2 ? axis2->values() : std::vector<double>{std::numeric_limits<double>::quiet_NaN()};
  const std::size_t n1 = grid.theta1.size();
  const std::size_t count = n1 * grid.theta2.size();
  std::vector<Landscape> maps(points, grid);
  for (auto& map : maps) map.values.resize(count);
  // not vector<bool>: every task writes its own bytes
  std::vector<std::vector<char>> failed(points, std::vector<char>(count, 0));
  const std::vector<std::size_t> source = for_each_grid_laminate(axis1, axis2, threads, [&](std::size_t k, std::span<const double> x) {
    const auto values = evaluate(x);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t p = 0; p < points; ++p) {
      maps[p].values[k] = values[p].value_or(PropellerCoefficients{nan, nan, nan});
      failed[p][k] = values[p] ? 0 : 1;
    }
  });
  for (std::size_t p = 0; p < points; ++p) {
    Landscape& map = maps[p];
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t from = source[k];
      if (from == k) ++map.analyses;
      if (from == k) continue;
      map.values[k] = map.values[from];
      failed[p][k] = failed[p][from];
    }
    map.failed.assign(failed[p].begin(), failed[p].end());
  }
  return maps;
}

namespace {

GridPoint best_where(const Landscape& map, Objective objective, const std::function<bool(const std::vector<double>&)>& keep) {
  const std::size_t n1 = map.theta1.size();
  const bool two_d = !std::isnan(map.theta2.front());
  std::optional<GridPoint> best;
  for (std::size_t k = 0; k < map.values.size(); ++k) {
    if (map.failed[k]) continue;
    std::vector<double> x{map.theta1[k % n1]};
    if (two_d) x.push_back(map.theta2[k / n1]);
    if (!keep(x)) continue;
    const double q = objective_quantity(objective, map.values[k]);
    const bool better = !best || (is_maximized(objective) ? q > best->quantity : q < best->quantity);
    if (better) best = GridPoint{x, q};
  }
  if (!best) throw AnalysisError("every analysis of the landscape grid failed (or none lies in the region)");
  return *best;
}

}  // namespace

GridPoint best_on_grid(const Landscape& map, Objective objective) {
  return best_where(map, objective, [](const std::vector<double>&) { return true; });
}

plot::Result plot_landscape(const Landscape& map, Objective objective, const std::string& title,
                            const std::vector<std::vector<double>>& path_deg,
                            const std::vector<LandscapeMarker>& markers, const std::filesystem::path& png) {
  plot::MapPlot p;
  p.title = title;
  p.x_label = "theta1 (deg)";
  p.y_label = "theta2 (deg)";
  p.z_label = std::string(quantity_name(objective));
  p.x = map.theta1;
  p.y = map.theta2;
  p.z.reserve(map.values.size());
  for (const auto& v : map.values) p.z.push_back(objective_quantity(objective, v));
  for (const auto& x : path_deg) {
    if (x.size() < 2) continue;
    p.path_x.push_back(x[0]);
    p.path_y.push_back(x[1]);
  }
  p.path_label = "CONMIN path";
  for (const auto& m : markers) p.markers.push_back({m.label, m.theta1, m.theta2, m.style});
  return plot::render(p, png);
}

}  // namespace propopt
