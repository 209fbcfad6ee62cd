// The one table of allowed input ranges (advance ratio, blade angle, ply angles, scales, element
// counts): the case reader, the typed case edits and the command line's `--help` all read it here.
#pragma once

#include <string>

namespace propopt {

// An interval of allowed values; an open end excludes its bound.
struct InputRange {
  double lo = 0.0, hi = 0.0;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const;  // false for NaN
  std::string text() const;       // "(0, 10]"
};

// InputError "<what> must be in <range> (got <v>)" unless range.contains(v).
void check_range(const InputRange& range, double v, const std::string& what);

namespace ranges {
// Operating point (the paper's Tables 1-3 lie at J = 0.5, 0.8 and beta75 = 15, 25 deg).
inline constexpr InputRange advance_ratio{0.0, 3.0, true, false};       // --J of analyze/optimize
inline constexpr InputRange case_advance_ratio{0.0, 10.0, true, true};  // "operating.J" of a case file
inline constexpr InputRange beta75_deg{0.0, 80.0, false, false};        // --beta75 of analyze/optimize
inline constexpr InputRange rpm{0.0, 1.0e6, true, true};                // "operating.rpm", --rpm
// What the coupled analysis itself accepts (sweeps, studies): wider than the command line's.
inline constexpr InputRange analysis_advance_ratio{0.0, 5.0, true, false};
inline constexpr InputRange analysis_beta75_deg{-10.0, 80.0, false, false};
// Ply angles: CONMIN's side constraints and the laminate's variables (degrees).
inline constexpr InputRange ply_angle_deg{-90.0, 90.0, false, false};
// Settings the calibrations and hypotheses edit (case_settings.hpp).
inline constexpr InputRange chord_scale{0.0, 10.0, true, false};        // "propeller.chord_scale" (bem validates it too)
inline constexpr InputRange datum_offset_deg{-15.0, 15.0, false, false};
inline constexpr InputRange cd_scale{0.0, 100.0, true, true};           // "airfoil.cd_scale"
inline constexpr InputRange thickness_scale{0.0, 10.0, true, false};    // "structure.thickness_scale"
inline constexpr InputRange pitch_axis_over_c{0.0, 1.0, false, false};  // "structure.pitch_axis_over_c"
}  // namespace ranges

// Element counts and their limits.
inline constexpr int kMaxChordElements = 16;     // "structure.chord_elements" in 1..16 (the paper's 4)
inline constexpr int kMaxBladeElements = 10000;  // "analysis.elements", `propopt bem --elements`
inline constexpr int kMaxLoopPasses = 10000;     // "aeroelastic.max_passes"

// The theta grid of the paper's Figs. 5-7 over ranges::ply_angle_deg: 7.5 deg steps, 25 points.
inline constexpr int kFigure5ThetaPoints = 25;

}  // namespace propopt
