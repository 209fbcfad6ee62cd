// Reader of the coupled-analysis case file (case_file.hpp) into the typed Case (case.hpp).
#include "propopt/case_formats/case_file.hpp"

#include "propopt/case_formats/bem_case.hpp"
#include "propopt/case_formats/case_key_values.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <variant>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_limits.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/formats/json_block.hpp"
#include "propopt/formats/reference_data.hpp"

namespace propopt {
namespace {

using nlohmann::json;

fem::Material read_material(const JsonBlock& b) {
  reject_keys_not_in_table(b, "material");
  for (const char* k : {"E11", "E22", "G12", "G13", "G23", "nu12"})
    if (!b.has(k)) throw InputError(b.path(k) + " is required (Pa; nu12 dimensionless)");
  fem::Material m{};
  m.E11 = key_number(b, "material.E11");
  m.E22 = key_number(b, "material.E22");
  m.G12 = key_number(b, "material.G12");
  m.G13 = key_number(b, "material.G13");
  m.G23 = key_number(b, "material.G23");
  check_range(ranges::modulus_ratio, m.E11 / m.E22, b.path("E11") + " / " + b.path("E22"));
  m.nu12 = b.number_in("nu12", 0, {-1.0, std::sqrt(m.E11 / m.E22), true, false});
  if (b.has("strengths")) m.strengths = read_strengths(b.block("strengths"));
  try {
    m.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(b.where() + ": " + e.what());
  }
  return m;
}

MetalBlade read_metal(const JsonBlock& b) {
  reject_keys_not_in_table(b, "metal");
  MetalBlade m;
  m.name = b.text_or("name", m.name);
  m.E = key_number(b, "metal.E", m.E);
  m.nu = key_number(b, "metal.nu", m.nu);
  m.density = key_number(b, "metal.density", m.density);
  return m;
}

void read_laminate(const JsonBlock& b, Case& c) {
  reject_keys_not_in_table(b, "laminate");
  c.ply_order = ply_order_from(b.text_or("order", "outer_first"), b.path("order"));
  try {
    c.set_laminate(b.text_or("stack", c.laminate_stack));
  } catch (const InputError& e) {
    throw InputError(b.path("stack") + ": " + e.what());
  }
  if (!b.has("values")) return;
  const JsonBlock v = b.block("values");
  for (const auto& [key, value] : b.at("values").items())
    c.laminate_values[c.laminate_variable_index(key, v.path(key))] = key_number_named(v, "laminate.values.<variable>", key, 0.0);
}

std::vector<double> read_fractions(const JsonBlock& b, const std::string& key) {
  const auto out = b.number_list(key);
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!(out[i] > 0.0) || out[i] > 1.0) throw InputError(b.path(key + "[" + std::to_string(i) + "]") + " must be a number in (0, 1]");
  return out;
}

StructureSettings read_structure(const JsonBlock& b) {
  reject_keys_not_in_table(b, "structure");
  StructureSettings s;
  if (b.has("chordwise_thickness"))
    s.chordwise_thickness = chordwise_thickness_from(b.text("chordwise_thickness"), b.path("chordwise_thickness"));
  s.edge_thickness_fraction = key_number(b, "structure.edge_thickness_fraction", s.edge_thickness_fraction);
  s.thickness_scale = key_number(b, "structure.thickness_scale", s.thickness_scale);
  s.pitch_axis_over_c = key_number(b, "structure.pitch_axis_over_c", s.pitch_axis_over_c);
  s.chord_elements = key_count(b, "structure.chord_elements", s.chord_elements);
  if (b.has("ply_thickness_fractions")) s.ply_thickness_fractions = read_fractions(b, "ply_thickness_fractions");
  s.twist_measure = b.choice<TwistMeasure>("twist_measure", s.twist_measure,
      {{"chord_slope", TwistMeasure::chord_slope}, {"mean_rotation", TwistMeasure::mean_rotation}});
  using SI = fem::PlateSettings::ShearIntegration;
  s.plate.shear_integration = b.choice<SI>("shear_integration", s.plate.shear_integration,
      {{"selective", SI::selective}, {"full", SI::full}});
  s.plate.shear_correction = key_number(b, "structure.shear_correction", s.plate.shear_correction);
  using SV = fem::PlateSettings::Solver;
  s.plate.solver = b.choice<SV>("solver", s.plate.solver,
      {{"banded_lapack", SV::banded_lapack}, {"sparse_cholesky", SV::sparse_cholesky},
       {"banded_condensed", SV::banded_condensed}});
  return s;
}

AeroelasticSettings read_aeroelastic(const JsonBlock& b) {
  reject_keys_not_in_table(b, "aeroelastic");
  AeroelasticSettings a;
  a.tolerance_deg = key_number(b, "aeroelastic.tolerance_deg", a.tolerance_deg);
  a.max_passes = key_count(b, "aeroelastic.max_passes", a.max_passes);
  a.relaxation = key_number(b, "aeroelastic.relaxation", a.relaxation);
  a.aitken = b.boolean_or("aitken", a.aitken);
  a.divergence_twist_deg = key_number(b, "aeroelastic.divergence_twist_deg", a.divergence_twist_deg);
  a.centrifugal_stiffening = b.boolean_or("centrifugal_stiffening", a.centrifugal_stiffening);
  return a;
}

}  // namespace

Case case_from_json(const json& j, const std::filesystem::path& case_dir, bool allow_large) {
  const JsonBlock top(j, "");
  reject_keys_not_in_table(top, "");
  for (const char* k : {"propeller", "airfoil", "operating", "material"})
    if (!top.has(k)) throw InputError(std::string("the case file has no \"") + k + "\" block");
  if (top.has("optimization")) (void)top.block("optimization");  // optimize_settings.cpp reads it
  Case c;
  c.propeller = read_propeller(top.at("propeller"), case_dir);
  const AirfoilBlock airfoil = read_airfoil_block(top.at("airfoil"), case_dir);
  c.airfoil_unscaled = airfoil.section;
  c.airfoil = airfoil.section;
  if (airfoil.cd_scale) c.set_cd_scale(*airfoil.cd_scale);
  c.set_cd_polar(airfoil.cd_polar_k, airfoil.cd_polar_cl0);
  c.operating = read_operating(top.at("operating"));
  c.analysis = read_analysis(top.has("analysis") ? top.at("analysis") : json::object());
  const JsonBlock material = top.block("material");
  c.material = read_material(material);
  c.material_density = read_density(material, c.material_density);
  c.material_density_given = material.has("density");
  if (top.has("metal")) c.metal = read_metal(top.block("metal"));
  read_laminate(top.has("laminate") ? top.block("laminate") : JsonBlock(json::object(), "laminate"), c);
  if (top.has("structure")) c.structure = read_structure(top.block("structure"));
  if (top.has("aeroelastic")) c.aeroelastic = read_aeroelastic(top.block("aeroelastic"));
  c.validate();
  // The blade's plate mesh is analysis.elements x structure.chord_elements: both within their
  // ranges, their product may still need gigabytes of band storage (10000 x 16: 9 GB).
  limits::check_work_bytes(limits::band_matrix_bytes(c.analysis.elements, c.structure.chord_elements),
                           "the blade mesh of analysis.elements x structure.chord_elements = " +
                               std::to_string(c.analysis.elements) + " x " + std::to_string(c.structure.chord_elements) +
                               ": the band stiffness matrix",
                           allow_large, 0, "lower analysis.elements or structure.chord_elements, or --allow-large runs it anyway");
  // Within that, the analysis holds two factored models and the mesh's own data at once.
  limits::check_work_bytes(limits::blade_analysis_bytes(c.analysis.elements, c.structure.chord_elements),
                           "the blade mesh of analysis.elements x structure.chord_elements = " +
                               std::to_string(c.analysis.elements) + " x " + std::to_string(c.structure.chord_elements) +
                               ": the coupled analysis (two factored plate models, the metal blade and a laminate)",
                           allow_large, 0, "lower analysis.elements or structure.chord_elements, or --allow-large runs it anyway");
  return c;
}

fem::Strengths read_strengths(const JsonBlock& b) {
  reject_keys_not_in_table(b, "material.strengths");
  for (const char* k : {"Xt", "Xc", "Yt", "Yc", "S12"})
    if (!b.has(k)) throw InputError(b.path(k) + " is required (Pa, > 0)");
  return {key_number(b, "material.strengths.Xt"), key_number(b, "material.strengths.Xc"), key_number(b, "material.strengths.Yt"),
          key_number(b, "material.strengths.Yc"), key_number(b, "material.strengths.S12")};
}

double read_density(const JsonBlock& b, double fallback) { return key_number(b, "material.density", fallback); }

Case load_case(const std::filesystem::path& path, bool allow_large) {
  return load_case(path, read_json_file(path), allow_large);
}

Case load_case(const std::filesystem::path& path, const json& j, bool allow_large) {
  try {
    Case c = case_from_json(j, path.parent_path(), allow_large);
    c.file = path;
    return c;
  } catch (const InputError& e) {
    throw InputError(path.string() + ": " + e.what());
  } catch (const json::exception& e) {  // a value of the wrong type that no reader checked
    throw InputError(path.string() + ": " + e.what());
  }
}

json::json_pointer case_key_pointer(const std::string& key) {
  std::string p;
  std::size_t begin = 0;
  while (begin <= key.size()) {
    const std::size_t end = std::min(key.find('.', begin), key.size());
    p += "/" + key.substr(begin, end - begin);
    begin = end + 1;
  }
  return json::json_pointer(p);
}

void record_setting(json& case_json, const CaseSetting& setting) {
  std::visit([&](const auto& v) { case_json[case_key_pointer(setting.key)] = v; }, setting.value);
}

json with_absolute_paths(json case_json, const std::filesystem::path& case_dir) {
  for (const char* key : {"propeller.stations_csv", "airfoil.table"}) {
    const auto ptr = case_key_pointer(key);
    if (!case_json.contains(ptr) || !case_json.at(ptr).is_string()) continue;
    const std::filesystem::path p(case_json.at(ptr).get<std::string>());
    if (!p.is_absolute()) case_json[ptr] = std::filesystem::absolute(case_dir / p).lexically_normal().string();
  }
  return case_json;
}

std::filesystem::path default_case_path() {
  if (const char* env = std::getenv("PROPOPT_DEFAULT_CASE"); env && *env) return env;
  return reference_dir() / "cases" / "default.json";
}

Case default_case() { return load_case(default_case_path()); }

}  // namespace propopt
