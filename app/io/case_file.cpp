// Reader of the coupled-analysis case file (case_file.hpp) into the typed Case (case.hpp).
#include "case_file.hpp"

#include "bem_case.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include "errors.hpp"
#include "reference_data.hpp"

namespace propopt {
namespace {

using nlohmann::json;

std::string join(const std::string& where, const std::string& key) { return where.empty() ? key : where + "." + key; }

template <class T>
std::string str(T v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void require_object(const json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where + " must be a JSON object");
}

void reject_unknown(const json& j, const std::string& where, const std::set<std::string>& allowed) {
  for (const auto& [key, value] : j.items()) {
    if (allowed.count(key)) continue;
    std::string list;
    for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
    throw InputError("unknown key " + join(where, key) + " (allowed: " + list + ")");
  }
}

double number(const json& j, const std::string& key, const std::string& where, double fallback, double lo,
              double hi, bool lo_open = false) {
  if (!j.contains(key)) return fallback;
  const auto& v = j.at(key);
  const std::string path = join(where, key);
  if (!v.is_number()) throw InputError(path + " must be a number");
  const double x = v.get<double>();
  const bool below = lo_open ? !(x > lo) : !(x >= lo);
  if (!std::isfinite(x) || below || !(x <= hi))
    throw InputError(path + " must be in " + (lo_open ? "(" : "[") + str(lo) + ", " + str(hi) + "] (got " + str(x) + ")");
  return x;
}

int integer(const json& j, const std::string& key, const std::string& where, int fallback, int lo, int hi) {
  if (!j.contains(key)) return fallback;
  const auto& v = j.at(key);
  if (!v.is_number_integer()) throw InputError(join(where, key) + " must be an integer");
  const auto x = v.get<long long>();
  if (x < lo || x > hi)
    throw InputError(join(where, key) + " must be in [" + str(lo) + ", " + str(hi) + "] (got " + str(x) + ")");
  return static_cast<int>(x);
}

bool boolean(const json& j, const std::string& key, const std::string& where, bool fallback) {
  if (!j.contains(key)) return fallback;
  if (!j.at(key).is_boolean()) throw InputError(join(where, key) + " must be true or false");
  return j.at(key).get<bool>();
}

std::string text(const json& j, const std::string& key, const std::string& where, const std::string& fallback) {
  if (!j.contains(key)) return fallback;
  if (!j.at(key).is_string()) throw InputError(join(where, key) + " must be a string");
  return j.at(key).get<std::string>();
}

template <class Enum>
Enum choice(const json& j, const std::string& key, const std::string& where, Enum fallback,
            const std::vector<std::pair<std::string, Enum>>& options) {
  if (!j.contains(key)) return fallback;
  const std::string v = text(j, key, where, "");
  std::string list;
  for (const auto& [name, value] : options) {
    if (name == v) return value;
    list += (list.empty() ? "" : ", ") + name;
  }
  throw InputError(join(where, key) + " must be one of " + list + " (got \"" + v + "\")");
}

constexpr double kMaxModulus = 1.0e13;  // Pa; anything above is a unit mistake
constexpr double kMaxDensity = 1.0e5;   // kg/m^3; anything above is a unit mistake

// Ply strengths for the failure-index constraints (Pa; Xc, Yc as magnitudes), the keys of the
// plate case's material.strengths (propopt plate).
fem::Strengths read_strengths(const json& j, const std::string& where) {
  require_object(j, where);
  reject_unknown(j, where, {"Xt", "Xc", "Yt", "Yc", "S12", "notes"});
  for (const char* k : {"Xt", "Xc", "Yt", "Yc", "S12"})
    if (!j.contains(k)) throw InputError(join(where, k) + " is required (Pa, > 0)");
  return {number(j, "Xt", where, 0, 0, kMaxModulus, true), number(j, "Xc", where, 0, 0, kMaxModulus, true),
          number(j, "Yt", where, 0, 0, kMaxModulus, true), number(j, "Yc", where, 0, 0, kMaxModulus, true),
          number(j, "S12", where, 0, 0, kMaxModulus, true)};
}

fem::Material read_material(const json& j, const std::string& where) {
  require_object(j, where);
  reject_unknown(j, where, {"name", "E11", "E22", "G12", "G13", "G23", "nu12", "density", "strengths", "notes"});
  for (const char* k : {"E11", "E22", "G12", "G13", "G23", "nu12"})
    if (!j.contains(k)) throw InputError(join(where, k) + " is required (Pa; nu12 dimensionless)");
  fem::Material m{};
  m.E11 = number(j, "E11", where, 0, 0, kMaxModulus, true);
  m.E22 = number(j, "E22", where, 0, 0, kMaxModulus, true);
  m.G12 = number(j, "G12", where, 0, 0, kMaxModulus, true);
  m.G13 = number(j, "G13", where, 0, 0, kMaxModulus, true);
  m.G23 = number(j, "G23", where, 0, 0, kMaxModulus, true);
  m.nu12 = number(j, "nu12", where, 0, -1, std::sqrt(m.E11 / m.E22), true);
  if (j.contains("strengths")) m.strengths = read_strengths(j.at("strengths"), join(where, "strengths"));
  try {
    m.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(where + ": " + e.what());
  }
  return m;
}

MetalBlade read_metal(const json& j, const std::string& where) {
  require_object(j, where);
  reject_unknown(j, where, {"name", "E", "nu", "density", "notes"});
  MetalBlade m;
  m.name = text(j, "name", where, m.name);
  m.E = number(j, "E", where, m.E, 0, kMaxModulus, true);
  m.nu = number(j, "nu", where, m.nu, -1, 0.5, true);
  m.density = number(j, "density", where, m.density, 0, kMaxDensity, true);
  return m;
}

void read_laminate(const json& j, const std::string& where, Case& c) {
  require_object(j, where);
  reject_unknown(j, where, {"stack", "values", "order"});
  c.ply_order = ply_order_from(text(j, "order", where, "outer_first"), join(where, "order"));
  try {
    c.laminate = with_ply_order(parse_laminate(text(j, "stack", where, "[0/90/theta]s")), c.ply_order);
  } catch (const InputError& e) {
    throw InputError(join(where, "stack") + ": " + e.what());
  }
  c.laminate_values.assign(c.laminate.variables.size(), 0.0);
  if (!j.contains("values")) return;
  const auto& v = j.at("values");
  const std::string vw = join(where, "values");
  require_object(v, vw);
  for (const auto& [key, value] : v.items()) {
    const auto it = std::find(c.laminate.variables.begin(), c.laminate.variables.end(), key);
    if (it == c.laminate.variables.end())
      throw InputError("unknown key " + join(vw, key) + ": the stack \"" + c.laminate.text + "\" has no such variable");
    c.laminate_values[static_cast<std::size_t>(it - c.laminate.variables.begin())] = number(v, key, vw, 0, -90, 90);
  }
}

StructureSettings read_structure(const json& j, const std::string& where) {
  require_object(j, where);
  reject_unknown(j, where, {"chordwise_thickness", "edge_thickness_fraction", "thickness_scale", "pitch_axis_over_c",
                            "chord_elements", "ply_thickness_fractions", "twist_measure", "shear_integration",
                            "shear_correction", "solver", "notes"});
  StructureSettings s;
  s.chordwise_thickness = choice<ChordwiseThickness>(j, "chordwise_thickness", where, s.chordwise_thickness,
      {{"uniform", ChordwiseThickness::uniform}, {"parabolic", ChordwiseThickness::parabolic}, {"naca4", ChordwiseThickness::naca4}});
  s.edge_thickness_fraction = number(j, "edge_thickness_fraction", where, s.edge_thickness_fraction, 0, 1, true);
  s.thickness_scale = number(j, "thickness_scale", where, s.thickness_scale, 0, 10, true);
  s.pitch_axis_over_c = number(j, "pitch_axis_over_c", where, s.pitch_axis_over_c, 0, 1);
  s.chord_elements = integer(j, "chord_elements", where, s.chord_elements, 1, 16);
  if (j.contains("ply_thickness_fractions")) {
    const auto& f = j.at("ply_thickness_fractions");
    if (!f.is_array()) throw InputError(join(where, "ply_thickness_fractions") + " must be a list of numbers");
    for (std::size_t i = 0; i < f.size(); ++i) {
      const std::string p = join(where, "ply_thickness_fractions[" + std::to_string(i) + "]");
      if (!f[i].is_number() || !(f[i].get<double>() > 0.0) || f[i].get<double>() > 1.0)
        throw InputError(p + " must be a number in (0, 1]");
      s.ply_thickness_fractions.push_back(f[i].get<double>());
    }
  }
  s.twist_measure = choice<TwistMeasure>(j, "twist_measure", where, s.twist_measure,
      {{"chord_slope", TwistMeasure::chord_slope}, {"mean_rotation", TwistMeasure::mean_rotation}});
  using SI = fem::PlateSettings::ShearIntegration;
  s.plate.shear_integration = choice<SI>(j, "shear_integration", where, s.plate.shear_integration,
      {{"selective", SI::selective}, {"full", SI::full}});
  s.plate.shear_correction = number(j, "shear_correction", where, s.plate.shear_correction, 0, 1, true);
  using SV = fem::PlateSettings::Solver;
  s.plate.solver = choice<SV>(j, "solver", where, s.plate.solver,
      {{"banded_lapack", SV::banded_lapack}, {"sparse_cholesky", SV::sparse_cholesky}});
  return s;
}

AeroelasticSettings read_aeroelastic(const json& j, const std::string& where) {
  require_object(j, where);
  reject_unknown(j, where, {"tolerance_deg", "max_passes", "relaxation", "aitken", "divergence_twist_deg",
                            "centrifugal_stiffening", "notes"});
  AeroelasticSettings a;
  a.tolerance_deg = number(j, "tolerance_deg", where, a.tolerance_deg, 0, 1, true);
  a.max_passes = integer(j, "max_passes", where, a.max_passes, 1, 10000);
  a.relaxation = number(j, "relaxation", where, a.relaxation, 0, 1.5, true);
  a.aitken = boolean(j, "aitken", where, a.aitken);
  a.divergence_twist_deg = number(j, "divergence_twist_deg", where, a.divergence_twist_deg, 0, 90, true);
  a.centrifugal_stiffening = boolean(j, "centrifugal_stiffening", where, a.centrifugal_stiffening);
  return a;
}

}  // namespace

Case case_from_json(const json& j, const std::filesystem::path& case_dir) {
  require_object(j, "the case file");
  reject_unknown(j, "", {"description", "notes", "propeller", "airfoil", "operating", "analysis", "material", "metal",
                         "laminate", "structure", "aeroelastic", "optimization"});
  for (const char* k : {"propeller", "airfoil", "operating", "material"})
    if (!j.contains(k)) throw InputError(std::string("the case file has no \"") + k + "\" block");
  Case c;
  c.source = j;
  if (j.contains("optimization")) {
    require_object(j.at("optimization"), "optimization");
    c.optimization = j.at("optimization");
  }
  c.propeller = read_propeller(j.at("propeller"), case_dir);
  c.airfoil = read_airfoil(j.at("airfoil"), case_dir);
  c.operating = read_operating(j.at("operating"));
  c.analysis = read_analysis(j.contains("analysis") ? j.at("analysis") : json::object());
  c.material = read_material(j.at("material"), "material");
  c.material_density = number(j.at("material"), "density", "material", c.material_density, 0, kMaxDensity, true);
  if (j.contains("metal")) c.metal = read_metal(j.at("metal"), "metal");
  read_laminate(j.contains("laminate") ? j.at("laminate") : json::object(), "laminate", c);
  if (j.contains("structure")) c.structure = read_structure(j.at("structure"), "structure");
  if (j.contains("aeroelastic")) c.aeroelastic = read_aeroelastic(j.at("aeroelastic"), "aeroelastic");
  c.validate();
  return c;
}

Case load_case(const std::filesystem::path& path) {
  const json j = read_json_file(path);
  try {
    Case c = case_from_json(j, path.parent_path());
    c.file = path;
    return c;
  } catch (const InputError& e) {
    throw InputError(path.string() + ": " + e.what());
  }
}

std::filesystem::path default_case_path() {
  if (const char* env = std::getenv("PROPOPT_DEFAULT_CASE"); env && *env) return env;
  return reference_dir() / "cases" / "default.json";
}

Case default_case() { return load_case(default_case_path()); }

}  // namespace propopt
