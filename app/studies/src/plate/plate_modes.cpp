// Natural modes of a `propopt plate` case and their output.
#include "propopt/studies/plate/plate_modes.hpp"

#include <cstdio>

#include "propopt/base/errors.hpp"
#include "propopt/common/number_text.hpp"

namespace propopt {
namespace {

using propopt_common::formatted;
constexpr auto kModesDigits = propopt_common::significant(12);  // modes.csv

}  // namespace

PlateModes solve_plate_modes(const PlateCase& c, int count, const fem::SolveMonitor& monitor) {
  if (!c.density) throw InputError("missing key 'material.density' (kg/m^3, > 0): --modes needs the mass of the plate");
  if (count < 1) throw InputError("'--modes' must be an integer >= 1 (got " + std::to_string(count) + ")");
  PlateModes out{plate_case_mesh(c), {}};
  fem::ModalSettings settings;
  settings.modes = count;
  try {
    out.modes = fem::natural_modes(out.mesh, c.material, c.layup, fem::PlyDensities::uniform(*c.density), c.boundary,
                                   interruptible_settings(c, monitor), settings);
  } catch (const fem::SingularStiffness& e) {
    throw AnalysisError(std::string("plate stiffness: ") + e.what());
  } catch (const fem::ModalAnalysisError& e) {
    throw AnalysisError(std::string("modal analysis: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("'--modes' or plate case: ") + e.what());
  }
  return out;
}

void add_modes_json(nlohmann::json& result, const PlateModes& m) {
  nlohmann::json frequencies = nlohmann::json::array(), modes = nlohmann::json::array();
  for (std::size_t k = 0; k < m.modes.size(); ++k) {
    const auto& mode = m.modes[k];
    const auto& c = mode.classification;
    frequencies.push_back(mode.frequency_hz);
    modes.push_back({{"mode", k + 1},
                     {"frequency_hz", mode.frequency_hz},
                     {"kind", fem::to_string(c.kind)},
                     {"spanwise_nodal_points", c.spanwise_nodal_points},
                     {"in_plane_fraction", c.in_plane_fraction},
                     {"bending_fraction", c.bending_fraction},
                     {"torsion_fraction", c.torsion_fraction},
                     {"chordwise_fraction", c.chordwise_fraction}});
  }
  result["frequencies_hz"] = frequencies;
  result["modes"] = modes;
  result["mode_shapes"] = "modes.csv (mode,node,x,y,u,v,w,phi_x,phi_y; mass-normalised, largest entry positive)";
}

std::string mode_shapes_csv(const PlateModes& m) {
  std::string csv = "mode,node,x,y,u,v,w,phi_x,phi_y\n";
  for (std::size_t k = 0; k < m.modes.size(); ++k)
    for (int n = 0; n < m.mesh.num_nodes(); ++n) {
      const auto& p = m.mesh.nodes[static_cast<std::size_t>(n)];
      csv += std::to_string(k + 1) + "," + std::to_string(n) + "," + formatted(p.x(), kModesDigits) + "," +
             formatted(p.y(), kModesDigits);
      for (int c = 0; c < fem::kDofPerNode; ++c) csv += "," + formatted(m.modes[k].shape(fem::dof_index(n, c)), kModesDigits);
      csv += "\n";
    }
  return csv;
}

}  // namespace propopt
