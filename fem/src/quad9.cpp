// Shape functions and Gauss rules of the 9-node Lagrange quadrilateral.
#include "quad9.hpp"

#include <cmath>
#include <stdexcept>

namespace fem::quad9 {

Line3 line3(double s) {
  // Nodes at s = -1, 0, +1: N = s(s-1)/2, 1 - s^2, s(s+1)/2.
  return Line3{{0.5 * s * (s - 1.0), 1.0 - s * s, 0.5 * s * (s + 1.0)},
               {s - 0.5, -2.0 * s, s + 0.5}};
}

ShapeValues shape(double xi, double eta) {
  const Line3 a = line3(xi), b = line3(eta);
  ShapeValues v;
  for (int k = 0; k < kNodes; ++k) {
    // Node coordinate -1, 0, +1 -> index 0, 1, 2 of the 1-D polynomials.
    const auto i = static_cast<std::size_t>(kXi[static_cast<std::size_t>(k)] + 1.0);
    const auto j = static_cast<std::size_t>(kEta[static_cast<std::size_t>(k)] + 1.0);
    v.N(k) = a.N[i] * b.N[j];
    v.dN_dxi(k) = a.dN[i] * b.N[j];
    v.dN_deta(k) = a.N[i] * b.dN[j];
  }
  return v;
}

std::vector<std::pair<double, double>> gauss_line(int n) {
  if (n == 2) {
    const double g = 1.0 / std::sqrt(3.0);
    return {{-g, 1.0}, {g, 1.0}};
  }
  if (n == 3) {
    const double g = std::sqrt(0.6);
    return {{-g, 5.0 / 9.0}, {0.0, 8.0 / 9.0}, {g, 5.0 / 9.0}};
  }
  throw std::invalid_argument("gauss_line: only 2- and 3-point rules are provided");
}

std::vector<GaussPoint> gauss_rule(int n) {
  const auto line = gauss_line(n);
  std::vector<GaussPoint> pts;
  for (const auto& [eta, we] : line)
    for (const auto& [xi, wx] : line) pts.push_back({xi, eta, wx * we});
  return pts;
}

}  // namespace fem::quad9
