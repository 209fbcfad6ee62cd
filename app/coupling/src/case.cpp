// Validation of the typed coupled-analysis case (case.hpp).
#include "propopt/coupling/case.hpp"

#include <cmath>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/coupling/case_keys.hpp"

namespace propopt {

const char* to_string(ChordwiseThickness shape) {
  switch (shape) {
    case ChordwiseThickness::uniform: return "uniform";
    case ChordwiseThickness::parabolic: return "parabolic";
    case ChordwiseThickness::naca4: return "naca4";
  }
  return "?";
}

ChordwiseThickness chordwise_thickness_from(const std::string& name, const std::string& field) {
  for (const ChordwiseThickness t : {ChordwiseThickness::uniform, ChordwiseThickness::parabolic, ChordwiseThickness::naca4})
    if (name == to_string(t)) return t;
  throw InputError(field + " must be one of uniform, parabolic, naca4 (got \"" + name + "\")");
}

std::size_t Case::laminate_variable_index(const std::string& name, const std::string& key_path) const {
  for (std::size_t i = 0; i < laminate.variables.size(); ++i)
    if (laminate.variables[i] == name) return i;
  throw InputError("unknown key " + key_path + ": the stack \"" + laminate.text + "\" has no such variable");
}

void Case::set_laminate(std::string_view stack_text) {
  laminate = with_ply_order(parse_laminate(stack_text), ply_order);
  laminate_stack = std::string(stack_text);
  laminate_values.assign(laminate.variables.size(), 0.0);
}

void Case::set_ply_order(PlyOrder order) {
  laminate = with_ply_order(parse_laminate(laminate_stack), order);
  ply_order = order;
}

void Case::set_cd_scale(double scale) {
  const std::optional<double> before = cd_scale;
  cd_scale = scale;
  try {
    wrap_airfoil("airfoil.cd_scale");
  } catch (const InputError&) {
    cd_scale = before;
    throw;
  }
}

void Case::set_cd_polar(double k, double cl0) {
  const double k_before = cd_polar_k, cl0_before = cd_polar_cl0;
  cd_polar_k = k;
  cd_polar_cl0 = cl0;
  try {
    wrap_airfoil("airfoil.cd_polar");
  } catch (const InputError&) {
    cd_polar_k = k_before;
    cd_polar_cl0 = cl0_before;
    throw;
  }
}

void Case::wrap_airfoil(const std::string& key) {
  if (!airfoil_unscaled) throw InputError("airfoil: missing");
  try {
    std::shared_ptr<const bem::SectionModel> section = airfoil_unscaled;
    if (cd_scale) section = std::make_shared<bem::DragScaledSection>(section, *cd_scale);
    // No wrapper at k = 0: the section data's drag exactly as without the setting.
    if (cd_polar_k != 0.0) section = std::make_shared<bem::DragPolarSection>(section, cd_polar_k, cd_polar_cl0);
    airfoil = std::move(section);
  } catch (const std::invalid_argument& e) {
    throw InputError(key + ": " + e.what());
  }
}

OperatingCondition Case::default_condition() const {
  return {operating.J.empty() ? 0.5 : operating.J.front(), propeller.beta75_deg.value_or(15.0)};
}

void Case::validate() const {
  if (!airfoil) throw InputError("airfoil: missing");
  const auto plies = static_cast<std::size_t>(laminate.ply_count());
  if (!structure.ply_thickness_fractions.empty()) {
    if (structure.ply_thickness_fractions.size() != plies)
      throw InputError("structure.ply_thickness_fractions has " + std::to_string(structure.ply_thickness_fractions.size()) +
                       " entries but the laminate \"" + laminate.text + "\" has " + std::to_string(plies) + " plies");
    double sum = 0;
    for (const double f : structure.ply_thickness_fractions) sum += f;
    if (std::abs(sum - 1.0) > 1e-6) throw InputError("structure.ply_thickness_fractions must sum to 1 (got " + number_text(sum) + ")");
  }
  // A Case built in code (the library's users, the tests) has passed no reader: the rotational speed,
  // which bem cannot bound (n = rpm / 60 near 0 overflows the coefficients), is checked by its key.
  check_key_value("operating.rpm", operating.rpm);
  try {
    propeller.validate();
    bem::validate(analysis);
    material.validate();
    metal.material().validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

}  // namespace propopt
