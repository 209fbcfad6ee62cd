// `propopt plate CASE.json --modes N`: the lowest natural frequencies and mode shapes of the plate
// case (fem/modal.hpp), as result.json fields and a long-format CSV of the shapes.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fem/modal.hpp"
#include "propopt/studies/plate/plate_case.hpp"

namespace propopt {

struct PlateModes {
  fem::Mesh mesh;
  std::vector<fem::NaturalMode> modes;
};

// Throws InputError for a missing material.density or a count outside [1, free DOF] (naming
// --modes), AnalysisError for a singular stiffness or an eigensolver failure.
// The solve checks for a signal between its phases, once an element and once a Lanczos step, and
// reports them to `monitor` if given (as solve_plate_case).
PlateModes solve_plate_modes(const PlateCase& c, int count, const fem::SolveMonitor& monitor = {});

// Adds "frequencies_hz" and "modes" (kind, spanwise nodal points, deflection shares) to result.json.
void add_modes_json(nlohmann::json& result, const PlateModes& m);

// mode,node,x,y,u,v,w,phi_x,phi_y: every mode at every node, mass-normalised (phi^T M phi = 1).
std::string mode_shapes_csv(const PlateModes& m);

}  // namespace propopt
