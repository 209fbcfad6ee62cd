#include "propopt/studies/optimize/optimize_objective.hpp"

#include <numbers>

#include "propopt/base/errors.hpp"

namespace propopt {

Objective parse_objective(std::string_view name) {
  if (name == "max-CT") return Objective::max_CT;
  if (name == "min-CP") return Objective::min_CP;
  if (name == "max-eta") return Objective::max_eta;
  throw InputError("--objective '" + std::string(name) + "' is not one of max-CT, min-CP, max-eta");
}

Objective objective_from_paper_name(std::string_view name) {
  for (Objective o : kAllObjectives)
    if (paper_name(o) == name) return o;
  throw InputError("objective '" + std::string(name) + "' is not one of 'max C_T', 'min C_P', 'max eta'");
}

std::string_view cli_name(Objective o) {
  switch (o) {
    case Objective::max_CT: return "max-CT";
    case Objective::min_CP: return "min-CP";
    case Objective::max_eta: return "max-eta";
  }
  return "";
}

std::string_view paper_name(Objective o) {
  switch (o) {
    case Objective::max_CT: return "max C_T";
    case Objective::min_CP: return "min C_P";
    case Objective::max_eta: return "max eta";
  }
  return "";
}

std::string_view quantity_name(Objective o) {
  switch (o) {
    case Objective::max_CT: return "C_T";
    case Objective::min_CP: return "C_P";
    case Objective::max_eta: return "eta";
  }
  return "";
}

bool is_maximized(Objective o) { return o != Objective::min_CP; }

double objective_quantity(Objective o, const PropellerCoefficients& c) {
  switch (o) {
    case Objective::max_CT: return c.CT;
    case Objective::min_CP: return c.CP;
    case Objective::max_eta: return c.eta;
  }
  return 0.0;
}

double improvement_percent(Objective o, double initial, double optimum) {
  const double change = is_maximized(o) ? optimum - initial : initial - optimum;
  return 100.0 * change / initial;
}

double conmin_objective(Objective o, const ObjectiveFormulation& f, const PropellerCoefficients& c) {
  const double sign = is_maximized(o) ? -1.0 : 1.0;
  return sign * f.objective_scale * objective_quantity(o, c);
}

double to_variable_unit(const ObjectiveFormulation& f, double degrees) {
  return f.angle_unit == AngleUnit::degrees ? degrees : degrees * std::numbers::pi / 180.0;
}

double to_degrees(const ObjectiveFormulation& f, double variable) {
  return f.angle_unit == AngleUnit::degrees ? variable : variable * 180.0 / std::numbers::pi;
}

}  // namespace propopt
