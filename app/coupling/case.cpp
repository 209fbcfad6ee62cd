// Validation of the typed coupled-analysis case (case.hpp).
#include "case.hpp"

#include <cmath>

#include "errors.hpp"
#include "input_ranges.hpp"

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
  if (!airfoil_unscaled) throw InputError("airfoil: missing");
  try {
    airfoil = std::make_shared<bem::DragScaledSection>(airfoil_unscaled, scale);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("airfoil.cd_scale: ") + e.what());
  }
  cd_scale = scale;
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
  if (!(operating.rpm > 0.0)) throw InputError("operating.rpm must be > 0");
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
