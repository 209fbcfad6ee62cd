// 9-node Lagrange quadrilateral: shape functions (tensor products of the quadratic Lagrange
// polynomials) and the Gauss-Legendre rules used by the element (internal header).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace fem::quad9 {

constexpr int kNodes = 9;
using Vector9 = Eigen::Matrix<double, 9, 1>;

// Natural coordinates of the element nodes (corners, mid-sides, centre; see mesh.hpp).
constexpr std::array<double, 9> kXi = {-1, 1, 1, -1, 0, 1, 0, -1, 0};
constexpr std::array<double, 9> kEta = {-1, -1, 1, 1, -1, 0, 1, 0, 0};

struct ShapeValues {
  Vector9 N, dN_dxi, dN_deta;
};
ShapeValues shape(double xi, double eta);

// Quadratic Lagrange polynomials on [-1, 1] through -1, 0, +1 and their derivatives.
struct Line3 {
  std::array<double, 3> N, dN;
};
Line3 line3(double s);

struct GaussPoint {
  double xi, eta, weight;
};
// n x n Gauss-Legendre points on [-1, 1]^2 (n = 2 or 3).
std::vector<GaussPoint> gauss_rule(int n);
// n Gauss-Legendre points on [-1, 1] (n = 2 or 3): (s, weight).
std::vector<std::pair<double, double>> gauss_line(int n);

// The three element nodes of edge k (0: 0-4-1, 1: 1-5-2, 2: 2-6-3, 3: 3-7-0), in order.
constexpr std::array<std::array<int, 3>, 4> kEdgeNodes = {{{0, 4, 1}, {1, 5, 2}, {2, 6, 3}, {3, 7, 0}}};

}  // namespace fem::quad9
