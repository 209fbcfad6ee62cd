// Reading, validating and solving a `propopt plate` case.
#include "propopt/studies/plate/plate_case.hpp"

#include <cmath>
#include <fstream>
#include <numbers>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_limits.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/formats/input_file.hpp"
#include "propopt/formats/json_block.hpp"
#include "propopt/runtime/interrupt.hpp"

namespace propopt {
namespace {

using nlohmann::json;

// A positive number within `range` (a length, modulus, strength or density: the bound above
// catches unit mistakes and overflow, e.g. a length of 1e300 that no element could map).
double positive(const JsonBlock& b, const std::string& key, const InputRange& range) {
  const double x = b.number(key);
  require_input(x > 0.0, b.path(key), "> 0", x);
  check_range(range, x, b.path(key));
  return x;
}

void parse_geometry(const JsonBlock& g, PlateCase& c) {
  g.reject_unknown({"length", "width", "thickness"});
  c.length = positive(g, "length", ranges::plate_length_m);
  c.width = positive(g, "width", ranges::plate_length_m);
  if (g.is_object("thickness")) {
    const JsonBlock t = g.block("thickness");
    t.reject_unknown({"root", "tip"});
    c.h_root = positive(t, "root", ranges::plate_length_m);
    c.h_tip = positive(t, "tip", ranges::plate_length_m);
  } else {
    c.h_root = c.h_tip = positive(g, "thickness", ranges::plate_length_m);
  }
}

std::optional<fem::Strengths> parse_strengths(const JsonBlock& m) {
  if (!m.has("strengths")) return std::nullopt;
  const JsonBlock s = m.block("strengths");
  s.reject_unknown({"Xt", "Xc", "Yt", "Yc", "S12"});
  return fem::Strengths{positive(s, "Xt", ranges::modulus_pa), positive(s, "Xc", ranges::modulus_pa), positive(s, "Yt", ranges::modulus_pa), positive(s, "Yc", ranges::modulus_pa), positive(s, "S12", ranges::modulus_pa)};
}

bool parse_material(const JsonBlock& m, PlateCase& c) {
  if (m.has("density")) c.density = positive(m, "density", ranges::density_kg_m3);
  if (m.has("E") || m.has("nu")) {
    m.reject_unknown({"E", "nu", "density", "strengths"});
    const double E = positive(m, "E", ranges::modulus_pa);
    const double nu = m.number_in("nu", ranges::plate_isotropic_nu);
    c.material = fem::Material::isotropic(E, nu);
    c.material.strengths = parse_strengths(m);
    return true;
  }
  m.reject_unknown({"E11", "E22", "G12", "G13", "G23", "nu12", "density", "strengths"});
  c.material = fem::Material{positive(m, "E11", ranges::modulus_pa), positive(m, "E22", ranges::modulus_pa), positive(m, "G12", ranges::modulus_pa), positive(m, "G13", ranges::modulus_pa),
                             positive(m, "G23", ranges::modulus_pa), 0.0, parse_strengths(m)};
  check_range(ranges::modulus_ratio, c.material.E11 / c.material.E22, m.path("E11") + " / " + m.path("E22"));
  c.material.nu12 = m.number("nu12");
  // Positive-definite orthotropic compliance: nu12 > -1 and nu12^2 E22/E11 < 1.
  if (!(c.material.nu12 > -1.0 && c.material.nu12 * c.material.nu12 * c.material.E22 / c.material.E11 < 1.0))
    throw InputError(m.path("nu12") + " must satisfy -1 < nu12 and nu12^2 E22/E11 < 1 (got " + number_text(c.material.nu12) + ")");
  return false;
}

void parse_layup(const JsonBlock& j, PlateCase& c) {
  const auto angles = j.number_list("layup");
  check_count(ranges::plate_plies, static_cast<long long>(angles.size()), "the number of ply angles in 'layup'");
  for (std::size_t k = 0; k < angles.size(); ++k)
    check_range(ranges::plate_ply_angle_deg, angles[k], "layup[" + std::to_string(k) + "] (degrees)");
  c.layup = fem::Layup{};
  c.layup.angles_deg = angles;
}

void parse_load(const JsonBlock& l, PlateCase& c) {
  l.reject_unknown({"pressure", "sinusoidal_pressure", "tip_line_load"});
  if (l.size() != 1) throw InputError("load must have exactly one of: pressure, sinusoidal_pressure, tip_line_load");
  const std::string key = l.keys().front();
  c.load_value = l.number(key);
  c.load_kind = key == "pressure" ? PlateLoadKind::pressure
              : key == "sinusoidal_pressure" ? PlateLoadKind::sinusoidal_pressure : PlateLoadKind::tip_line_load;
}

void parse_mesh(const JsonBlock& m, PlateCase& c) {
  m.reject_unknown({"span_elements", "chord_elements"});
  c.span_elements = m.integer_in("span_elements", c.span_elements, ranges::plate_mesh_elements);
  c.chord_elements = m.integer_in("chord_elements", c.chord_elements, ranges::plate_mesh_elements);
  if (static_cast<long long>(c.span_elements) * c.chord_elements > ranges::kMaxPlateMeshElements)
    throw InputError("mesh: span_elements * chord_elements must be <= " + std::to_string(ranges::kMaxPlateMeshElements));
}

void parse_settings(const JsonBlock& s, PlateCase& c) {
  using ShearIntegration = fem::PlateSettings::ShearIntegration;
  using Solver = fem::PlateSettings::Solver;
  s.reject_unknown({"shear_integration", "shear_correction", "solver", "zero_bending_twisting_coupling"});
  c.settings.shear_integration = s.choice("shear_integration", c.settings.shear_integration,
                                          {{"selective", ShearIntegration::selective}, {"full", ShearIntegration::full}});
  c.settings.shear_correction = s.number_in("shear_correction", c.settings.shear_correction, ranges::plate_shear_correction);
  c.settings.solver =
      s.choice("solver", c.settings.solver, {{"banded", Solver::banded_lapack}, {"sparse", Solver::sparse_cholesky},
                                             {"condensed", Solver::banded_condensed}});
  c.settings.zero_bending_twisting_coupling =
      s.boolean_or("zero_bending_twisting_coupling", c.settings.zero_bending_twisting_coupling);
}

}  // namespace

double plate_band_bytes(const PlateCase& c) { return limits::band_matrix_bytes(c.span_elements, c.chord_elements); }
double plate_factor_flops(const PlateCase& c) { return limits::band_factor_flops(c.span_elements, c.chord_elements); }

namespace {
// Refused before anything is allocated, unless allow_large (then the estimate goes to stderr).
void check_plate_size(const PlateCase& c, bool allow_large) {
  limits::check_work_bytes(plate_band_bytes(c),
                           "mesh: " + std::to_string(c.span_elements) + " x " + std::to_string(c.chord_elements) +
                               " elements (mesh.span_elements x mesh.chord_elements): the band stiffness matrix",
                           allow_large, plate_factor_flops(c));
}
}  // namespace

PlateCase parse_plate_case(const json& json, bool allow_large) {
  const JsonBlock j(json, "");
  j.reject_unknown({"geometry", "material", "layup", "boundary", "load", "mesh", "settings"});
  PlateCase c;
  parse_geometry(j.block("geometry"), c);
  const bool isotropic = parse_material(j.block("material"), c);
  if (j.has("layup")) parse_layup(j, c);
  else if (!isotropic) throw InputError("layup is missing (required for an orthotropic material)");
  (void)j.at("boundary");  // required: "boundary is missing"
  c.boundary = j.choice("boundary", fem::Boundary::clamped_root,
                        {{"clamped-root", fem::Boundary::clamped_root},
                         {"simply-supported-ss1", fem::Boundary::simply_supported_ss1},
                         {"simply-supported-ss2", fem::Boundary::simply_supported_ss2}});
  parse_load(j.block("load"), c);
  if (j.has("mesh")) parse_mesh(j.block("mesh"), c);
  if (j.has("settings")) parse_settings(j.block("settings"), c);
  check_plate_size(c, allow_large);
  return c;
}

PlateCase read_plate_case(const std::filesystem::path& file, bool allow_large) {
  try {
    return parse_plate_case(read_strict_json_file(file, "case file"), allow_large);
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind("case file '", 0) == 0 || what.rfind(file.string() + ":", 0) == 0) throw;
    throw InputError(file.string() + ": " + what);  // name the file before the key path
  } catch (const json::exception& e) {  // a value of the wrong type that no reader checked
    throw InputError(file.string() + ": " + e.what());
  }
}

fem::Mesh plate_case_mesh(const PlateCase& c) {
  auto mesh = fem::rectangle_mesh(c.length, c.width, c.span_elements, c.chord_elements);
  mesh.set_linear_thickness_along_x(c.h_root, c.h_tip);
  return mesh;
}

fem::PlateSettings interruptible_settings(const PlateCase& c, const fem::SolveMonitor& monitor) {
  fem::PlateSettings s = c.settings;
  s.monitor = [monitor](fem::SolvePhase phase, long done, long total) {
    throw_if_interrupted();
    if (monitor) monitor(phase, done, total);
  };
  return s;
}

PlateResult solve_plate_case(const PlateCase& c, const fem::SolveMonitor& monitor) {
  try {
    const auto mesh = plate_case_mesh(c);
    const fem::PlateModel model(mesh, c.material, c.layup, c.boundary, interruptible_settings(c, monitor));
    const double L = c.length, B = c.width, q = c.load_value;
    Eigen::VectorXd f;
    switch (c.load_kind) {
      case PlateLoadKind::pressure: f = model.pressure_load([q](double, double) { return q; }); break;
      case PlateLoadKind::sinusoidal_pressure:
        f = model.pressure_load([=](double x, double y) {
          return q * std::sin(std::numbers::pi * x / L) * std::sin(std::numbers::pi * y / B);
        });
        break;
      case PlateLoadKind::tip_line_load: f = model.tip_line_load(q); break;
    }
    const auto u = model.solve(f);
    PlateResult r{};
    r.w_tip_mid = model.w_at(u, L, B / 2);
    r.w_tip_y0 = model.w_at(u, L, 0.0);
    r.w_tip_yB = model.w_at(u, L, B);
    r.tip_twist_rad = (r.w_tip_yB - r.w_tip_y0) / B;
    r.w_center = model.w_at(u, L / 2, B / 2);
    // The nodal deflection of largest magnitude, with its sign.
    int worst = 0;
    for (int n = 0; n < model.num_nodes(); ++n)
      if (std::abs(u(fem::dof_index(n, fem::kW))) > std::abs(u(fem::dof_index(worst, fem::kW)))) worst = n;
    r.w_max = u(fem::dof_index(worst, fem::kW));
    r.w_max_x = mesh.nodes[static_cast<std::size_t>(worst)].x();
    r.w_max_y = mesh.nodes[static_cast<std::size_t>(worst)].y();
    r.nodes = model.num_nodes();
    r.equations = model.num_equations();
    r.bandwidth = model.bandwidth();
    for (double v : {r.w_tip_mid, r.w_tip_y0, r.w_tip_yB, r.w_center, r.w_max})
      if (!std::isfinite(v)) throw AnalysisError("plate solution is not finite");
    return r;
  } catch (const fem::SingularStiffness& e) {
    throw AnalysisError(std::string("plate stiffness: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("plate case: ") + e.what());
  }
}

namespace {

const char* solver_description(fem::PlateSettings::Solver solver) {
  switch (solver) {
    case fem::PlateSettings::Solver::banded_lapack: return "banded LAPACK dpbtrf";
    case fem::PlateSettings::Solver::sparse_cholesky: return "Eigen sparse Cholesky";
    case fem::PlateSettings::Solver::banded_condensed: return "banded LAPACK dpbtrf, element centre nodes condensed";
  }
  return "";
}

}  // namespace

nlohmann::json plate_result_json(const PlateCase& c, const PlateResult& r) {
  json j;
  j["w_tip_mid"] = r.w_tip_mid;
  j["w_tip_y0"] = r.w_tip_y0;
  j["w_tip_yB"] = r.w_tip_yB;
  j["tip_twist_rad"] = r.tip_twist_rad;
  j["w_center"] = r.w_center;
  j["w_max"] = r.w_max;
  j["w_max_at"] = {{"x", r.w_max_x}, {"y", r.w_max_y}};
  j["units"] = "m (deflections, w positive toward +z), rad (tip twist = (w(L,B) - w(L,0))/B)";
  j["mesh"] = {{"span_elements", c.span_elements}, {"chord_elements", c.chord_elements}, {"nodes", r.nodes},
               {"equations", r.equations}, {"half_bandwidth", r.bandwidth}};
  j["element"] = {{"type", "9-node Lagrange quadrilateral, FSDT, 5 DOF a node"},
                  {"shear_integration", c.settings.shear_integration == fem::PlateSettings::ShearIntegration::selective ? "selective (2x2)" : "full (3x3)"},
                  {"shear_correction", c.settings.shear_correction},
                  {"solver", solver_description(c.settings.solver)}};
  return j;
}

}  // namespace propopt
