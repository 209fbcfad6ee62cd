// A program of another project using the installed bem: one blade element 0.8 R..R of a 2 m,
// 2-blade propeller (chord 0.1 m, beta 20 deg) at J = 0.5 and 600 rpm, kinematic inflow. Exit 0
// when C_T and C_P are the hand calculation's 0.0598233 and 0.0325000 (tests/bem/element_test.cpp,
// BladeElement.KinematicOneElementGivesTheTextbookForces, where the forces are worked out).
#include <bem/bem.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>

int main() {
  bem::Propeller propeller;
  propeller.diameter = 2.0;
  propeller.blades = 2;
  propeller.hub_radius_over_R = 0.8;
  propeller.stations = {{0.8, 0.05, 20.0, 0.12}, {1.0, 0.05, 20.0, 0.12}};
  bem::LinearSection::Parameters q;
  q.cl_alpha_per_rad = 5.654867;
  q.alpha0_rad = -5.0 * std::numbers::pi / 180.0;
  q.cl_max = 2.0;
  q.cl_min = -2.0;
  q.cd0 = 0.008;
  q.cl_at_cd0 = 0.3;
  q.cd2 = 0.01;
  q.cm = -0.05;
  const bem::LinearSection section(q);
  bem::AnalysisSettings settings;
  settings.inflow = bem::Inflow::kinematic;
  settings.elements = 1;
  const auto perf = bem::analyze(propeller, section, {0.5, 600.0}, settings);
  std::printf("C_T = %.7f, C_P = %.7f\n", perf.CT, perf.CP);
  return std::abs(perf.CT - 0.0598233) < 1e-7 && std::abs(perf.CP - 0.0325000) < 1e-7 ? 0 : 1;
}
