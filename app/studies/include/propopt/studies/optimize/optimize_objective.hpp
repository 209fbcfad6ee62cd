// The three design objectives of the paper (Tables 1-3: max C_T, min C_P, max eta) and how one of
// them becomes the scalar F(x) that CONMIN minimizes.
#pragma once

#include <string>
#include <string_view>

#include "propopt/case_formats/optimize_settings.hpp"  // ObjectiveFormulation

namespace propopt {

enum class Objective { max_CT, min_CP, max_eta };

inline constexpr Objective kAllObjectives[] = {Objective::max_CT, Objective::min_CP, Objective::max_eta};

// The three propeller coefficients one coupled analysis yields (Eqs. 5, 6 and 8 of the paper).
struct PropellerCoefficients {
  double CT = 0.0;
  double CP = 0.0;
  double eta = 0.0;
};

Objective parse_objective(std::string_view cli_name);         // "max-CT" | "min-CP" | "max-eta"; throws InputError
Objective objective_from_paper_name(std::string_view name);   // "max C_T" | "min C_P" | "max eta"; throws InputError
std::string_view cli_name(Objective objective);               // "max-CT"
std::string_view paper_name(Objective objective);             // "max C_T", as the paper's tables write it
std::string_view quantity_name(Objective objective);          // "C_T" | "C_P" | "eta"
bool is_maximized(Objective objective);

// The coefficient the objective is about (C_T for max-CT, ...).
double objective_quantity(Objective objective, const PropellerCoefficients& c);

// The paper's "% change" column, signed so that an improvement is positive:
// 100 (opt - init) / init when maximizing, 100 (init - opt) / init when minimizing.
double improvement_percent(Objective objective, double initial, double optimum);

// F(x) for CONMIN: the objective's quantity, negated when maximizing, times objective_scale.
double conmin_objective(Objective objective, const ObjectiveFormulation& f, const PropellerCoefficients& c);

// Degrees <-> the formulation's variable unit.
double to_variable_unit(const ObjectiveFormulation& f, double degrees);
double to_degrees(const ObjectiveFormulation& f, double variable);

}  // namespace propopt
