// Shared helpers of the fem tests: the benchmark materials and small plate set-ups.
#pragma once

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "fem/fem.hpp"

namespace fem_test {

// The "Reddy/Pagano material" of reference/fe-benchmarks/README.md, with E2 = 1.
inline fem::Material pagano_material() {
  const double E2 = 1.0;
  return fem::Material{25.0 * E2, E2, 0.5 * E2, 0.5 * E2, 0.2 * E2, 0.25, std::nullopt};
}

// The carbon/epoxy of the propopt plate example case (docs): E11 153 GPa, E22 10.9 GPa.
inline fem::Material carbon_epoxy() {
  return fem::Material{153e9, 10.9e9, 5.9e9, 5.9e9, 3.759e9, 0.3, std::nullopt};
}

// "0/90/90/0" -> {0, 90, 90, 0}; "(45/-45)2" -> 45/-45 repeated twice.
inline fem::Layup parse_layup(std::string text) {
  int repeat = 1;
  if (!text.empty() && text.front() == '(') {
    const auto close = text.find(')');
    repeat = std::stoi(text.substr(close + 1));
    text = text.substr(1, close - 1);
  }
  std::vector<double> one;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto slash = text.find('/', start);
    one.push_back(std::stod(text.substr(start, slash - start)));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  fem::Layup layup;
  for (int r = 0; r < repeat; ++r) layup.angles_deg.insert(layup.angles_deg.end(), one.begin(), one.end());
  return layup;
}

// The solver tests' tapered strip: 1 m x 0.1 m, 10 x 3 elements by default, clamped-root
// thickness 6 mm falling linearly to 3 mm, with a bending-twisting coupled laminate.
inline const fem::Layup kCoupledStripLayup{{0, 90, 22.5, 22.5, 90, 0}, {}};
inline fem::Mesh tapered_strip(int span = 10, int chord = 3) {
  auto mesh = fem::rectangle_mesh(1.0, 0.1, span, chord);
  mesh.set_linear_thickness_along_x(0.006, 0.003);
  return mesh;
}

}  // namespace fem_test
