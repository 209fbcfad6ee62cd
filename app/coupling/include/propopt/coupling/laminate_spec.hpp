// Stacking-sequence notation of the paper: "[0/90/theta]s", "[0/90/theta1/theta2]s", "[45/-45/0]".
// Each ply is a number (degrees) or a variable name (theta, theta1, ...) with an optional leading
// minus sign ("[theta/-theta]s"); a trailing "s" mirrors the list (symmetric laminate). The list is
// written bottom ply (z = -h/2) first, so "[0/90/theta]s" is 0/90/theta/theta/90/0 from the bottom.
// Ply angles are measured from the span axis toward the leading edge (see blade_structure.hpp).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace propopt {

struct LaminatePly {
  double angle_deg = 0.0;   // the number, or unused when variable >= 0
  int variable = -1;        // index into LaminateSpec::variables, -1 for a fixed angle
  double sign = 1.0;        // -1 for "-theta"
};

struct LaminateSpec {
  std::string text;                    // as written
  std::vector<std::string> variables;  // in order of first appearance
  std::vector<LaminatePly> half;       // the plies as written (before mirroring)
  bool symmetric = false;

  // The full stack, bottom to top, in degrees, with `values` substituted for the variables in the
  // order of `variables`. Throws InputError when the count of values differs from the variables.
  std::vector<double> ply_angles(std::span<const double> values = {}) const;
  int ply_count() const { return static_cast<int>(half.size()) * (symmetric ? 2 : 1); }
};

// Throws InputError naming the problem (empty list, bad token, angle outside [-90, 90]).
LaminateSpec parse_laminate(std::string_view text);

// "[0/90/30/30/90/0]" style text of a full stack, for reports.
std::string format_stack(std::span<const double> ply_angles_deg);

}  // namespace propopt
