// The one table of allowed input ranges (blade angle, ply angles, scales, counts, the plate case and the
// CONMIN problem file): the table of case keys (case_keys.hpp, what the case readers and edits check
// through) and the command line's `--help` read it here. bem validates its own inputs in bem/ (below
// app, it cannot include this header); where a range here repeats one of bem's, it says so.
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

// A number as the error messages show it: propopt_common::shown_number (6 significant digits).
std::string number_text(double v);
// The same with 10 significant digits: the wording of the messages of require_input (json_block.hpp).
std::string precise_number_text(double v);

// InputError "<what> must be in <range> (got <v>)" unless range.contains(v).
void check_range(const InputRange& range, double v, const std::string& what);

// An inclusive interval of allowed counts (element counts, print levels, threads).
struct CountRange {
  int lo = 0, hi = 0;
  constexpr bool contains(long long v) const { return v >= lo && v <= hi; }
  std::string text() const;  // "[1, 16]"
};
// InputError "<what> must be in <range> (got <v>)" unless range.contains(v).
void check_count(const CountRange& range, long long v, const std::string& what);

namespace ranges {
// Operating point (the paper's Tables 1-3 lie at J = 0.5, 0.8 and beta75 = 15, 25 deg).
inline constexpr InputRange advance_ratio{0.0, 3.0, true, false};       // --J of analyze/optimize
inline constexpr InputRange beta75_deg{0.0, 80.0, false, false};        // --beta75 of analyze/optimize
// rpm below 1 makes n = rpm/60 so small that J = V/(nD) and the coefficients overflow (NaN).
inline constexpr InputRange rpm{1.0, 1.0e6, false, true};               // "operating.rpm", --rpm
// What the coupled analysis itself accepts (sweeps, studies): wider than the command line's.
inline constexpr InputRange analysis_advance_ratio{0.0, 5.0, true, false};
inline constexpr InputRange analysis_beta75_deg{-10.0, 80.0, false, false};
// Ply angles: CONMIN's side constraints and the laminate's variables (degrees).
inline constexpr InputRange ply_angle_deg{-90.0, 90.0, false, false};
// Settings the calibrations and hypotheses edit (case_settings.hpp) that the command line shares; the
// ranges only a case file key has are in the table of case keys (case_keys.cpp).
inline constexpr InputRange chord_scale{0.0, 10.0, true, false};        // "propeller.chord_scale" (bem validates it too)
// The drag polar added to the section drag, k (cl - cl0)^2 (reference/ASSUMPTIONS.md "Section drag
// shape"): k up to 1, 100 times the shipped table's own 0.01 (0.25 at 0.5 off cl0, a stalled
// section's drag: beyond is no polar), cl0 within the lift of a real section, -1..2 (bem accepts
// any k >= 0 and any finite cl0).
inline constexpr InputRange cd_polar_k{0.0, 1.0, false, false};         // "airfoil.cd_polar_k"
inline constexpr InputRange cd_polar_cl0{-1.0, 2.0, false, false};      // "airfoil.cd_polar_cl0"
// E11 / E22 of an orthotropic material (case files, plate cases): real plies lie within 1..30; a
// ratio beyond this is a unit mistake (checked before nu12, whose bound depends on it).
inline constexpr InputRange modulus_ratio{1.0e-4, 1.0e4, false, false};
// Design constraints of `propopt optimize` (app/io/case_formats/include/propopt/case_formats/design_constraints.hpp): the case's list and flags.
inline constexpr InputRange safety_factor{0.0, 100.0, true, false};      // tsai_wu, max_stress
// The constraints divide by max_m and min_CT: a subnormal bound (5e-324) made them infinite.
inline constexpr InputRange tip_deflection_m{1.0e-6, 100.0, false, false};  // tip_deflection max_m (1 um up)
inline constexpr InputRange min_CT{1.0e-6, 10.0, false, false};             // thrust min_CT (or "metal")
inline constexpr InputRange frequency_margin{0.0, 10.0, false, false};   // frequency margin

// Element counts and their limits.
inline constexpr CountRange chord_elements{1, 16};  // "structure.chord_elements" (the paper's 4)
inline constexpr CountRange loop_passes{1, 10000};  // "aeroelastic.max_passes"

// The case file of `propopt plate` (plate_case.cpp) and its --modes.
inline constexpr CountRange plate_plies{1, 200};                           // entries of "layup"
inline constexpr InputRange plate_ply_angle_deg{-360.0, 360.0, false, false};  // "layup[k]"
inline constexpr InputRange plate_isotropic_nu{-1.0, 0.5, true, true};     // "material.nu"
inline constexpr InputRange plate_shear_correction{0.0, 1.0, true, false}; // "settings.shear_correction"
inline constexpr InputRange plate_length_m{0.0, 1000.0, true, false};        // "geometry.length", width, thickness
inline constexpr InputRange modulus_pa{0.0, 1.0e13, true, false};           // moduli and strengths (Pa): above is a unit mistake
inline constexpr InputRange density_kg_m3{0.0, 1.0e5, true, false};         // "material.density"
inline constexpr CountRange plate_mesh_elements{1, 1000};                  // "mesh.span_elements", "mesh.chord_elements"
inline constexpr long long kMaxPlateMeshElements = 40000;                  // span_elements * chord_elements
inline constexpr CountRange plate_modes{1, 10000};                         // `propopt plate --modes`

// CONMIN's print level IPRINT (a problem file's "options.IPRINT", `propopt conmin --iprint`, a
// case's "optimization.report_iprint"), NFDG, and the other legacy integer controls of a problem file.
inline constexpr CountRange conmin_iprint{0, 5};
inline constexpr CountRange conmin_nfdg{0, 2};
inline constexpr CountRange conmin_count{0, 1000000000};               // ITMAX, ICNDIR, N1..N5
inline constexpr CountRange conmin_signed{-1000000000, 1000000000};    // NSCAL, LINOBJ, ITRM
inline constexpr CountRange fd_threads{0, 256};                        // "optimization.fd_threads"
}  // namespace ranges

inline constexpr int kMaxBladeElements = 10000;  // "analysis.elements", `propopt bem --elements` (bem checks it too)

// The theta grid of the paper's Figs. 5-7 over ranges::ply_angle_deg: 7.5 deg steps, 25 points.
inline constexpr int kFigure5ThetaPoints = 25;

}  // namespace propopt
