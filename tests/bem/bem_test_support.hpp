// Shared helpers of the bem tests: the proxy propeller of reference/propeller-4102 and a linear section.
#pragma once

#include <filesystem>
#include <memory>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "bem/bem.hpp"
#include "bem_case.hpp"

namespace bem_test {

inline std::filesystem::path source_dir() { return PROPOPT_SOURCE_DIR; }
inline std::filesystem::path proxy_dir() { return source_dir() / "reference" / "propeller-4102"; }

// Navy 5868-9 (NACA TR 640) with the given blade count and setting, read as the shipped cases do.
inline bem::Propeller proxy_propeller(int blades, double beta75_deg) {
  const nlohmann::json j = {{"diameter", 3.048},           {"blades", blades},
                            {"hub_radius_over_R", 0.2},    {"stations_csv", "geometry.csv"},
                            {"beta_column", "beta_15_deg"}, {"beta75_deg", beta75_deg}};
  return propopt::read_propeller(j, proxy_dir());
}

inline std::unique_ptr<bem::SectionModel> proxy_airfoil() {
  const nlohmann::json j = {{"table", "airfoil.csv"}, {"beyond_table", "flat_plate"}};
  return propopt::read_airfoil(j, proxy_dir());
}

// The issue's example section: 2 pi * 0.9 lift slope, alpha0 = -5 deg, parabolic drag.
inline bem::LinearSection issue_linear_section() {
  bem::LinearSection::Parameters p;
  p.cl_alpha_per_rad = 5.654867;
  p.alpha0_rad = -5.0 * std::numbers::pi / 180.0;
  p.cl_max = 1.2;
  p.cl_min = -1.2;
  p.cd0 = 0.008;
  p.cl_at_cd0 = 0.3;
  p.cd2 = 0.01;
  return bem::LinearSection(p);
}

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace bem_test
