// Readers of the "propeller", "airfoil", "operating" and "analysis" blocks of a case file.
#include "propopt/case_formats/bem_case.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <map>
#include <numbers>

#include "propopt/base/errors.hpp"
#include "propopt/case_formats/airfoil_table.hpp"
#include "propopt/case_formats/case_key_values.hpp"
#include "propopt/formats/csv.hpp"
#include "propopt/formats/input_file.hpp"
#include "propopt/formats/json_block.hpp"

namespace propopt {
namespace {

namespace fs = std::filesystem;

double parse_number(const std::string& s, const std::string& where) {
  const std::optional<double> v = number_from_text(s);
  if (!v || !std::isfinite(*v)) throw InputError(where + " is not a number ('" + s + "')");
  return *v;
}

// A numeric CSV with a header line; '#' lines are comments. Returns the named columns per row.
std::vector<std::map<std::string, double>> read_numeric_csv(const fs::path& file, const std::string& where,
                                                            const std::vector<std::string>& columns) {
  std::istringstream in(read_input_file(file, where));
  std::vector<std::string> header;
  std::vector<std::map<std::string, double>> rows;
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto cells = split_csv_line(line);
    const std::string here = where + " ('" + file.filename().string() + "' line " + std::to_string(line_no) + ")";
    if (header.empty()) {
      header = cells;
      for (const auto& c : columns)
        if (std::find(header.begin(), header.end(), c) == header.end())
          throw InputError(here + ": the header has no column '" + c + "'");
      continue;
    }
    if (cells.size() != header.size())
      throw InputError(here + ": expected " + std::to_string(header.size()) + " values, found " +
                       std::to_string(cells.size()));
    std::map<std::string, double> row;
    for (std::size_t i = 0; i < header.size(); ++i)
      if (std::find(columns.begin(), columns.end(), header[i]) != columns.end())
        row[header[i]] = parse_number(cells[i], here + " column " + header[i]);
    rows.push_back(std::move(row));
  }
  if (header.empty()) throw InputError(where + ": '" + file.string() + "' has no header line");
  return rows;
}

std::vector<bem::Station> stations_from_json(const nlohmann::json& list, const std::string& where) {
  if (!list.is_array()) throw InputError(where + " must be a list of stations");
  std::vector<bem::Station> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const JsonBlock s(list[i], where + "[" + std::to_string(i) + "]");
    reject_keys_not_in_table(s, "propeller.stations[]", kBothCases);
    out.push_back({s.number("r_over_R"), s.number("chord_over_D"), s.number("beta_deg"), s.number("t_over_c")});
  }
  return out;
}

std::vector<bem::Station> stations_from_csv(const fs::path& file, const std::string& beta_column,
                                            const std::string& where) {
  const auto rows = read_numeric_csv(file, where, {"r_over_R", "chord_over_D", "t_over_c", beta_column});
  std::vector<bem::Station> out;
  for (const auto& r : rows)
    out.push_back({r.at("r_over_R"), r.at("chord_over_D"), r.at(beta_column), r.at("t_over_c")});
  return out;
}

fs::path resolve(const fs::path& case_dir, const std::string& name) {
  const fs::path p(name);
  return p.is_absolute() ? p : case_dir / p;
}

}  // namespace

bem::Propeller read_propeller(const nlohmann::json& block, const fs::path& case_dir, const std::string& where) {
  const JsonBlock b(block, where);
  reject_keys_not_in_table(b, "propeller", kBothCases);
  bem::Propeller p;
  p.diameter = key_number(b, "propeller.diameter");
  p.blades = b.integer("blades");
  p.hub_radius_over_R = b.number("hub_radius_over_R");
  p.beta75_deg = b.optional_number("beta75_deg");
  p.chord_scale = b.number_or("chord_scale", 1.0);
  p.datum_offset_deg = b.number_or("datum_offset_deg", 0.0);
  const bool list = b.has("stations"), csv = b.has("stations_csv");
  if (list == csv) throw InputError(where + " needs exactly one of \"stations\" (a list) or \"stations_csv\" (a file)");
  std::string station_source = b.path("stations");
  if (list) {
    if (b.has("beta_column")) throw InputError(b.path("beta_column") + " applies only with stations_csv");
    p.stations = stations_from_json(b.at("stations"), b.path("stations"));
  } else {
    const std::string file = b.text("stations_csv");
    p.stations = stations_from_csv(resolve(case_dir, file), b.text_or("beta_column", "beta_deg"), b.path("stations_csv"));
    station_source = b.path("stations_csv") + " ('" + file + "')";
  }
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    // The library names the field relative to the propeller ("stations[3].chord_over_D ...").
    std::string msg = e.what();
    if (csv && msg.rfind("stations", 0) == 0) msg += " in " + station_source + ", data rows counted from 0";
    throw InputError(where + "." + msg);
  }
  return p;
}

AirfoilBlock read_airfoil_block(const nlohmann::json& block, const fs::path& case_dir, const std::string& where) {
  const JsonBlock b(block, where);
  const std::string model = b.text_or("model", b.has("table") ? "table" : "");
  std::unique_ptr<bem::SectionModel> section;
  try {
    if (model == "linear") {
      reject_keys_not_in_table(b, "airfoil", kBothCases, "linear");
      bem::LinearSection::Parameters q;
      q.cl_alpha_per_rad = b.number("cl_alpha_per_rad");
      q.alpha0_rad = b.number("alpha0_deg") * std::numbers::pi / 180.0;
      q.cl_max = b.number("cl_max");
      q.cl_min = b.number("cl_min");
      q.cd0 = b.number("cd0");
      q.cl_at_cd0 = b.number("cl_at_cd0");
      q.cd2 = b.number("cd2");
      q.cm = b.number_or("cm", q.cm);
      section = std::make_unique<bem::LinearSection>(q);
    } else if (model == "table") {
      reject_keys_not_in_table(b, "airfoil", kBothCases, "table");
      bem::TableSettings t;
      const std::string beyond = b.text_or("beyond_table", "clip");
      if (beyond == "clip") t.beyond = bem::BeyondTable::clip;
      else if (beyond == "flat_plate") t.beyond = bem::BeyondTable::flat_plate;
      else throw InputError(b.path("beyond_table") + " must be \"clip\" or \"flat_plate\" (got \"" + beyond + "\")");
      t.blend_deg = b.number_or("blend_deg", t.blend_deg);
      t.cd90 = b.number_or("cd90", t.cd90);
      const fs::path file = resolve(case_dir, b.text("table"));
      section = std::make_unique<bem::TabulatedSection>(read_airfoil_table(file.string(), t));
    } else {
      throw InputError(b.path("model") + " must be \"linear\" or \"table\" (or give \"table\": \"file.csv\")");
    }
  } catch (const std::invalid_argument& e) {
    throw InputError(where + ": " + e.what());
  }
  AirfoilBlock out{std::move(section), std::nullopt};
  if (b.has("cd_scale")) out.cd_scale = key_number(b, "airfoil.cd_scale");
  out.cd_polar_k = key_number(b, "airfoil.cd_polar_k", out.cd_polar_k);
  out.cd_polar_cl0 = key_number(b, "airfoil.cd_polar_cl0", out.cd_polar_cl0);
  return out;
}

std::shared_ptr<const bem::SectionModel> read_airfoil(const nlohmann::json& block, const fs::path& case_dir,
                                                      const std::string& where) {
  AirfoilBlock a = read_airfoil_block(block, case_dir, where);
  std::shared_ptr<const bem::SectionModel> section = std::move(a.section);
  if (a.cd_scale) section = std::make_shared<bem::DragScaledSection>(std::move(section), *a.cd_scale);
  if (a.cd_polar_k != 0.0) section = std::make_shared<bem::DragPolarSection>(std::move(section), a.cd_polar_k, a.cd_polar_cl0);
  return section;
}

OperatingBlock read_operating(const nlohmann::json& block, const std::string& where) {
  const JsonBlock b(block, where);
  reject_keys_not_in_table(b, "operating", kBothCases);
  OperatingBlock op;
  op.rpm = key_number(b, "operating.rpm");
  op.rho = key_number(b, "operating.rho", op.rho);
  op.kinematic_viscosity = key_number(b, "operating.kinematic_viscosity", op.kinematic_viscosity);
  const auto& J = b.at("J");
  if (J.is_number()) {
    op.J.push_back(b.number("J"));
  } else if (J.is_array() && !J.empty()) {
    op.J = b.number_list("J");
  } else {
    throw InputError(b.path("J") + " must be a number or a non-empty list of numbers");
  }
  for (std::size_t i = 0; i < op.J.size(); ++i)
    check_key_value(case_key("operating.J"), op.J[i], b.path("J") + (J.is_array() ? "[" + std::to_string(i) + "]" : ""));
  return op;
}

bem::AnalysisSettings read_analysis(const nlohmann::json& block, const std::string& where) {
  bem::AnalysisSettings s;
  if (block.is_null()) return s;
  const JsonBlock b(block, where);
  reject_keys_not_in_table(b, "analysis", kBothCases);
  try {
    s.inflow = bem::inflow_from_string(b.text_or("inflow", bem::to_string(s.inflow)));
  } catch (const std::invalid_argument& e) {
    throw InputError(where + "." + e.what());
  }
  s.tip_loss = b.boolean_or("tip_loss", s.tip_loss);
  s.hub_loss = b.boolean_or("hub_loss", s.hub_loss);
  s.elements = key_count(b, "analysis.elements", s.elements);
  return s;
}

nlohmann::json read_json_file(const fs::path& file) { return read_strict_json_file(file, "case file"); }

BemCase read_bem_case(const fs::path& case_file) {
  const nlohmann::json j = read_json_file(case_file);
  try {
    return bem_case_from_json(j, case_file);
  } catch (const InputError& e) {
    throw InputError(case_file.string() + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(case_file.string() + ": " + e.what());
  }
}

BemCase bem_case_from_json(const nlohmann::json& j, const fs::path& case_file) {
  const JsonBlock top(j, "");
  reject_keys_not_in_table(top, "", kBemCase);
  const fs::path dir = case_file.parent_path();
  BemCase c;
  c.propeller = read_propeller(top.at("propeller"), dir);
  c.airfoil = read_airfoil(top.at("airfoil"), dir);
  c.operating = read_operating(top.at("operating"));
  c.analysis = read_analysis(top.has("analysis") ? j.at("analysis") : nlohmann::json{});
  return c;
}

}  // namespace propopt
