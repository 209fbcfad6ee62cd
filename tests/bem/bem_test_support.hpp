// Shared helpers of the bem tests: the proxy propeller of reference/propeller-4102 and a linear section.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bem/bem.hpp"

namespace bem_test {

inline std::filesystem::path source_dir() { return PROPOPT_SOURCE_DIR; }
inline std::filesystem::path proxy_dir() { return source_dir() / "reference" / "propeller-4102"; }

// The rows of one of the proxy's numeric CSV files by column name ('#' lines are comments): bem
// reads no files, so its tests read the shipped data here (app/io reads them for the program).
inline std::vector<std::map<std::string, double>> read_csv_rows(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + file.string());
  std::vector<std::string> header;
  std::vector<std::map<std::string, double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (header.empty()) {
      for (auto& c : cells) header.push_back(c.substr(0, c.find_last_not_of(" \t\r") + 1));
      continue;
    }
    std::map<std::string, double> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = std::stod(cells[i]);
    rows.push_back(std::move(row));
  }
  return rows;
}

// Navy 5868-9 (NACA TR 640) with the given blade count and setting, as the shipped cases describe it
// (reference/propeller-4102/geometry.csv, column beta_15_deg).
inline bem::Propeller proxy_propeller(int blades, double beta75_deg) {
  bem::Propeller p;
  p.diameter = 3.048;
  p.blades = blades;
  p.hub_radius_over_R = 0.2;
  p.beta75_deg = beta75_deg;
  for (const auto& r : read_csv_rows(proxy_dir() / "geometry.csv"))
    p.stations.push_back({r.at("r_over_R"), r.at("chord_over_D"), r.at("beta_15_deg"), r.at("t_over_c")});
  p.validate();
  return p;
}

// The Clark Y model of reference/propeller-4102/airfoil.csv.
inline bem::TabulatedSection proxy_table(bem::TableSettings settings = {}) {
  std::vector<bem::TabulatedSection::Row> rows;
  for (const auto& r : read_csv_rows(proxy_dir() / "airfoil.csv"))
    rows.push_back({r.at("t_over_c"), r.at("alpha_deg"), r.at("cl"), r.at("cd"), r.count("cm") ? r.at("cm") : 0.0});
  return bem::TabulatedSection(std::move(rows), settings);
}

// The same with the flat-plate rule beyond the table, as the shipped cases use it.
inline std::shared_ptr<const bem::SectionModel> proxy_airfoil() {
  bem::TableSettings t;
  t.beyond = bem::BeyondTable::flat_plate;
  return std::make_shared<bem::TabulatedSection>(proxy_table(t));
}

// The example linear section: 2 pi * 0.9 lift slope, alpha0 = -5 deg, parabolic drag.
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
