// The blade plate the fem benchmarks time (bench_fem_solve, bench_fem_factor_limit): a tapered
// planform, chord 0.10 m at the root to 0.06 m at the tip over 0.5 m, thickness 6 mm to 2 mm, the
// chord's leading edge swept slightly; 19 r x 4 r 9-node elements (r = 1: the paper's blade mesh).
#pragma once

#include <vector>

#include "fem/fem.hpp"

namespace fem_bench {

inline fem::Mesh blade(int refine) {
  const int n = 19 * refine;
  std::vector<fem::PlanformStation> stations;
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    stations.push_back({0.05 + 0.5 * s, -0.03 + 0.01 * s, 0.10 - 0.04 * s});
  }
  auto mesh = fem::blade_mesh(stations, 4 * refine);
  mesh.set_linear_thickness_along_x(0.006, 0.002);
  return mesh;
}

inline const fem::Material kCarbon{153e9, 10.9e9, 5.9e9, 5.9e9, 3.759e9, 0.3, std::nullopt};
inline const fem::Layup kLayup{{0, 90, 22.5, 22.5, 90, 0}, {}};

}  // namespace fem_bench
