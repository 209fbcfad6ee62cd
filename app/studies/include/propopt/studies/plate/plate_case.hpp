// The case file of `propopt plate`: a rectangular plate, its laminate, supports, load and mesh
// (docs/cli.md, "propopt plate"). Parsing validates every field and throws propopt::InputError naming
// the key and its allowed range.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "fem/fem.hpp"

namespace propopt {

enum class PlateLoadKind { pressure, sinusoidal_pressure, tip_line_load };

struct PlateCase {
  double length = 0, width = 0;          // m; x along length from the root, y along width
  double h_root = 0, h_tip = 0;          // m; equal for a uniform plate, linear in x otherwise
  fem::Material material{};
  std::optional<double> density;         // kg/m^3 ("material.density"), needed by --modes only
  fem::Layup layup = fem::Layup::single_layer();
  fem::Boundary boundary = fem::Boundary::clamped_root;
  PlateLoadKind load_kind = PlateLoadKind::pressure;
  double load_value = 0;                 // Pa (pressure, sinusoidal amplitude) or N (tip line load)
  int span_elements = 40, chord_elements = 4;
  fem::PlateSettings settings{};
};

// allow_large: accept a mesh whose band stiffness matrix exceeds limits::kMaxWorkBytes (see
// plate_band_bytes; `propopt plate --allow-large`).
PlateCase parse_plate_case(const nlohmann::json& j, bool allow_large = false);
PlateCase read_plate_case(const std::filesystem::path& file, bool allow_large = false);
// The bytes of the banded stiffness matrix of the case's mesh and the operations of its
// factorization (limits::band_matrix_bytes, band_factor_flops).
double plate_band_bytes(const PlateCase& c);
double plate_factor_flops(const PlateCase& c);

// Deflections of the solved case (m, rad): the fields of result.json.
struct PlateResult {
  double w_tip_mid, w_tip_y0, w_tip_yB, tip_twist_rad, w_center, w_max;
  double w_max_x, w_max_y;
  int nodes, equations, bandwidth;
};

// The case's rectangle mesh with its (linearly varying) thickness.
fem::Mesh plate_case_mesh(const PlateCase& c);
// Solves the case (fem errors -> InputError / AnalysisError). The solve checks for a signal
// (interrupt.hpp) once an element of the assembly and between its phases, and reports them to
// `monitor` (a progress display) if given.
PlateResult solve_plate_case(const PlateCase& c, const fem::SolveMonitor& monitor = {});
// c.settings with a monitor that throws Interrupted after a signal, then calls `monitor`.
fem::PlateSettings interruptible_settings(const PlateCase& c, const fem::SolveMonitor& monitor);
nlohmann::json plate_result_json(const PlateCase& c, const PlateResult& r);

}  // namespace propopt
