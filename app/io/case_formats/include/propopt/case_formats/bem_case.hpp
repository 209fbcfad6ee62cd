// Readers of the JSON case blocks of the blade element analysis: "propeller", "airfoil",
// "operating" and "analysis". The coupled-analysis case file reuses the first three. Every error is a
// propopt::InputError whose message names the key path, e.g.
// "propeller.stations[3].chord_over_D must be > 0 (got -0.1)".
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "bem/bem.hpp"
#include "propopt/coupling/case.hpp"  // OperatingBlock

namespace propopt {

// {"diameter", "blades", "hub_radius_over_R", "stations": [...] | "stations_csv": "file",
//  "beta_column": "beta_deg" (column of stations_csv used as beta), "beta75_deg" (optional)}.
// Relative paths are relative to case_dir. `where` is the key path used in messages.
bem::Propeller read_propeller(const nlohmann::json& block, const std::filesystem::path& case_dir,
                              const std::string& where = "propeller");

// {"model": "linear", cl_alpha_per_rad, alpha0_deg, cl_max, cl_min, cd0, cl_at_cd0, cd2[, cm]} or
// {"table": "file.csv"[, "beyond_table": "clip" | "flat_plate", "blend_deg", "cd90"]}; either with the
// optional "cd_scale" and drag polar "cd_polar_k", "cd_polar_cl0": cd = cd_scale cd + k (cl - cl0)^2.
std::shared_ptr<const bem::SectionModel> read_airfoil(const nlohmann::json& block,
                                                      const std::filesystem::path& case_dir,
                                                      const std::string& where = "airfoil");
// The same block as its section data and its optional "cd_scale" (read_airfoil wraps the one in the
// other; the coupled case keeps both so that a calibration can change the scale).
struct AirfoilBlock {
  std::shared_ptr<const bem::SectionModel> section;
  std::optional<double> cd_scale;
  double cd_polar_k = 0.0;    // "cd_polar_k" (0: no polar term)
  double cd_polar_cl0 = kDefaultCdPolarCl0;  // "cd_polar_cl0"
};
AirfoilBlock read_airfoil_block(const nlohmann::json& block, const std::filesystem::path& case_dir,
                                const std::string& where = "airfoil");

// {"rpm", "rho" (default 1.225), "kinematic_viscosity" (default 1.46e-5), "J": number or list}.
OperatingBlock read_operating(const nlohmann::json& block, const std::string& where = "operating");

// {"inflow": "momentum" | "kinematic", "tip_loss", "hub_loss", "elements"}; every key optional
// (defaults of bem::AnalysisSettings). A missing block gives the defaults.
bem::AnalysisSettings read_analysis(const nlohmann::json& block, const std::string& where = "analysis");

// A whole `propopt bem` case file.
struct BemCase {
  bem::Propeller propeller;
  std::shared_ptr<const bem::SectionModel> airfoil;
  OperatingBlock operating;
  bem::AnalysisSettings analysis;
};
BemCase read_bem_case(const std::filesystem::path& case_file);  // errors prefixed with the file name
// The same from the file's parsed JSON (data paths resolve against case_file's folder).
BemCase bem_case_from_json(const nlohmann::json& j, const std::filesystem::path& case_file);

// Parses a JSON file (InputError naming the file and the line on a syntax error).
nlohmann::json read_json_file(const std::filesystem::path& file);

}  // namespace propopt
