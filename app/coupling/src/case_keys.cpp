// The table of the case file's keys (case_keys.hpp) and the checks made from it.
#include "propopt/coupling/case_keys.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "propopt/base/errors.hpp"

namespace propopt {
namespace {

using T = KeyType;
using W = RangeWording;
using By = CheckedBy;

// Ranges used by one key only (the shared ones are named in input_ranges.hpp).
constexpr InputRange kDiameter{0.0, 100.0, true, false};               // m
constexpr InputRange kCaseAdvanceRatio{0.0, 10.0, true, true};         // the command line's --J is narrower
constexpr InputRange kDatumOffset{-15.0, 15.0, false, false};          // deg (bem checks it too)
constexpr InputRange kCdScale{0.0, 100.0, true, true};
constexpr InputRange kThicknessScale{0.0, 10.0, true, false};
constexpr InputRange kPitchAxis{0.0, 1.0, false, false};
constexpr InputRange kFractionOpenLow{0.0, 1.0, true, false};         // (0, 1]
constexpr InputRange kDensityAir{0.0, 2000.0, true, true};             // operating.rho, kg/m^3
constexpr InputRange kKinematicViscosity{0.0, 1.0, true, true};        // m^2/s
constexpr InputRange kPoisson{-1.0, 0.5, true, false};                 // an isotropic metal's nu
constexpr InputRange kTwistTolerance{0.0, 1.0, true, false};           // deg
constexpr InputRange kRelaxation{0.0, 1.5, true, false};
constexpr InputRange kDivergenceTwist{0.0, 90.0, true, false};         // deg
constexpr CountRange kBladeElements{1, kMaxBladeElements};
// The ranges bem checks (bem/src/propeller.cpp, section_linear.cpp, section_table.cpp), written here
// for the page; the test of the table checks that bem refuses just beyond each.
constexpr CountRange kBlades{1, 500};
constexpr InputRange kHubRadius{0.0, 0.95, false, true};
constexpr InputRange kStationRadius{0.0, 1.0, false, false};
constexpr InputRange kOpenUnit{0.0, 1.0, true, true};                   // (0, 1)
constexpr InputRange kBladeAngle{-90.0, 90.0, true, true};              // deg
constexpr InputRange kLiftSlope{0.0, 20.0, true, true};                 // per rad
constexpr InputRange kZeroLiftAngle{-28.64788975654116, 28.64788975654116, true, true};  // |alpha0| < 0.5 rad
constexpr InputRange kClMax{0.0, 5.0, true, true};
constexpr InputRange kClMin{-5.0, 0.0, true, true};
constexpr InputRange kCd0{0.0, 1.0, false, true};
constexpr InputRange kClAtCd0{-5.0, 5.0, true, true};
constexpr InputRange kCd2{0.0, 10.0, false, true};
constexpr InputRange kCm{-1.0, 1.0, true, true};
constexpr InputRange kBlend{0.0, 90.0, true, false};                    // deg
constexpr InputRange kCd90{0.0, 3.0, true, false};
constexpr InputRange kObjectiveScale{0.0, std::numeric_limits<double>::infinity(), true, true};  // > 0
constexpr CountRange kPerRev{1, 20};

constexpr CaseKey number(std::string_view key, unsigned formats, InputRange range, std::string_view fallback,
                         std::string_view unit, std::string_view meaning, W wording = W::plain, By by = By::table) {
  return {key, T::number, formats, {}, range, true, {}, false, {}, fallback, unit, meaning, wording, by};
}
constexpr CaseKey count(std::string_view key, unsigned formats, CountRange range, std::string_view fallback,
                        std::string_view meaning, W wording = W::plain, By by = By::table) {
  return {key, T::integer, formats, {}, {}, false, range, true, {}, fallback, {}, meaning, wording, by};
}
constexpr CaseKey words(std::string_view key, unsigned formats, std::string_view allowed, std::string_view fallback,
                        std::string_view meaning, By by = By::reader) {
  return {key, T::word, formats, {}, {}, false, {}, false, allowed, fallback, {}, meaning, W::plain, by};
}
constexpr CaseKey plain(std::string_view key, KeyType type, unsigned formats, std::string_view fallback,
                        std::string_view meaning, std::string_view unit = {}) {
  return {key, type, formats, {}, {}, false, {}, false, {}, fallback, unit, meaning, W::plain, By::reader};
}
constexpr CaseKey in_variant(CaseKey k, std::string_view variant) {
  k.variant = variant;
  return k;
}

constexpr unsigned kBoth = kBothCases;
constexpr unsigned kCoupled = kCoupledCase;

constexpr CaseKey kKeys[] = {
    plain("description", T::text, kBoth, "none", "free text about the case; not read"),
    plain("notes", T::any, kCoupled, "none", "free text or any JSON; not read (also inside most blocks)"),

    plain("propeller", T::block, kBoth, "required", "the blade geometry"),
    number("propeller.diameter", kBoth, kDiameter, "required", "m", "propeller diameter D",
           W::unit_after_key),
    count("propeller.blades", kBoth, kBlades, "required", "number of blades B", W::plain, By::bem),
    number("propeller.hub_radius_over_R", kBoth, kHubRadius, "required", "", "hub radius over tip radius; the blade starts there",
           W::plain, By::bem),
    plain("propeller.stations", T::blocks, kBoth, "one of stations, stations_csv",
          "the blade stations, strictly increasing in r/R (at least 2); beyond the first and last the end values are held"),
    number("propeller.stations[].r_over_R", kBoth, kStationRadius, "required", "", "radius of the station over R", W::plain, By::bem),
    number("propeller.stations[].chord_over_D", kBoth, kOpenUnit, "required", "", "chord over diameter", W::plain, By::bem),
    number("propeller.stations[].beta_deg", kBoth, kBladeAngle, "required", "deg", "blade angle of the chord", W::plain, By::bem),
    number("propeller.stations[].t_over_c", kBoth, kOpenUnit, "required", "", "thickness over chord", W::plain, By::bem),
    plain("propeller.stations_csv", T::text, kBoth, "one of stations, stations_csv",
          "CSV file of the stations (relative to the case file): columns r_over_R, chord_over_D, t_over_c and the blade-angle "
          "column beta_column; '#' lines are comments"),
    plain("propeller.beta_column", T::text, kBoth, "beta_deg", "the column of stations_csv read as the blade angle (only with stations_csv)"),
    number("propeller.beta75_deg", kBoth, kBladeAngle, "none", "deg",
           "blade angle at 0.75 R: the stations are rotated rigidly so that beta(0.75 R) equals it", W::plain, By::bem),
    number("propeller.chord_scale", kBoth, ranges::chord_scale, "1", "", "multiplies every chord (calibration)", W::plain, By::bem),
    number("propeller.datum_offset_deg", kBoth, kDatumOffset, "0", "deg",
           "added to every blade angle when the published beta and the section data use different datum lines "
           "(e.g. -2.0: a chord-line beta with Clark Y data of the flat face)",
           W::plain, By::bem),

    plain("airfoil", T::block, kBoth, "required", "the section model: \"model\": \"linear\", or a \"table\" file"),
    words("airfoil.model", kBoth, "linear|table", "table when \"table\" is given", "the section model"),
    in_variant(number("airfoil.cl_alpha_per_rad", kBoth, kLiftSlope, "required", "1/rad", "lift slope", W::plain, By::bem), "linear"),
    in_variant(number("airfoil.alpha0_deg", kBoth, kZeroLiftAngle, "required", "deg", "zero-lift angle (|alpha0| < 0.5 rad)", W::plain,
                      By::bem),
               "linear"),
    in_variant(number("airfoil.cl_max", kBoth, kClMax, "required", "", "largest lift coefficient (stall)", W::plain, By::bem), "linear"),
    in_variant(number("airfoil.cl_min", kBoth, kClMin, "required", "", "smallest lift coefficient", W::plain, By::bem), "linear"),
    in_variant(number("airfoil.cd0", kBoth, kCd0, "required", "", "least drag coefficient", W::plain, By::bem), "linear"),
    in_variant(number("airfoil.cl_at_cd0", kBoth, kClAtCd0, "required", "", "lift coefficient of least drag", W::plain, By::bem), "linear"),
    in_variant(number("airfoil.cd2", kBoth, kCd2, "required", "", "drag rise: cd = cd0 + cd2 (cl - cl_at_cd0)^2", W::plain, By::bem),
               "linear"),
    in_variant(number("airfoil.cm", kBoth, kCm, "0", "", "pitching moment coefficient about the quarter chord", W::plain, By::bem),
               "linear"),
    in_variant(plain("airfoil.table", T::text, kBoth, "required",
                     "CSV file of the section data (relative to the case file): columns t_over_c, alpha_deg, cl, cd[, cm] on one "
                     "angle grid for every thickness"),
               "table"),
    in_variant(words("airfoil.beyond_table", kBoth, "clip|flat_plate", "clip",
                     "beyond the table's angles: hold its end values, or blend into a flat plate"),
               "table"),
    in_variant(number("airfoil.blend_deg", kBoth, kBlend, "10", "deg", "width of the blend into the flat plate", W::plain, By::bem),
               "table"),
    in_variant(number("airfoil.cd90", kBoth, kCd90, "2", "", "flat-plate normal force coefficient at 90 deg (Hoerner)", W::plain, By::bem),
               "table"),
    number("airfoil.cd_scale", kBoth, kCdScale, "1 (none)", "", "multiplies the section drag (calibration)", W::precise),
    number("airfoil.cd_polar_k", kBoth, ranges::cd_polar_k, "0", "",
           "drag polar added to the section drag, cd = cd_scale cd + k (cl - cl0)^2 (0: none; reference/ASSUMPTIONS.md, "
           "\"Section drag shape\")"),
    number("airfoil.cd_polar_cl0", kBoth, ranges::cd_polar_cl0, "0.3", "", "lift of least drag of the drag polar"),

    plain("operating", T::block, kBoth, "required", "the operating state"),
    number("operating.rpm", kBoth, ranges::rpm, "required", "rpm", "rotational speed"),
    number("operating.rho", kBoth, kDensityAir, "1.225", "kg/m^3", "air density", W::precise),
    number("operating.kinematic_viscosity", kBoth, kKinematicViscosity, "1.46e-05", "m^2/s", "kinematic viscosity of the air",
           W::precise),
    number("operating.J", kBoth, kCaseAdvanceRatio, "required", "",
           "advance ratio V/(nD): one number or a non-empty list; the first is the default operating point", W::precise),

    plain("analysis", T::block, kBoth, "optional", "the blade element analysis"),
    words("analysis.inflow", kBoth, "momentum|kinematic", "momentum",
          "momentum: blade element momentum theory with Prandtl tip loss; kinematic: the paper's Eqs. (2)-(3)", By::bem),
    plain("analysis.tip_loss", T::boolean, kBoth, "true", "Prandtl tip loss (momentum inflow)"),
    plain("analysis.hub_loss", T::boolean, kBoth, "false", "Prandtl hub loss (momentum inflow)"),
    count("analysis.elements", kBoth, kBladeElements, "19", "equal-width blade elements, midpoint rule (the paper's 19)", W::dots),

    plain("material", T::block, kCoupled, "required", "the composite ply"),
    plain("material.name", T::text, kCoupled, "none", "a name; not read"),
    number("material.E11", kCoupled, ranges::modulus_pa, "required", "Pa", "modulus along the fibres"),
    number("material.E22", kCoupled, ranges::modulus_pa, "required", "Pa",
           "modulus across the fibres (E11 / E22 in [0.0001, 10000])"),
    number("material.G12", kCoupled, ranges::modulus_pa, "required", "Pa", "in-plane shear modulus"),
    number("material.G13", kCoupled, ranges::modulus_pa, "required", "Pa", "transverse shear modulus"),
    number("material.G23", kCoupled, ranges::modulus_pa, "required", "Pa", "transverse shear modulus"),
    {"material.nu12", T::number, kCoupled, {}, {}, false, {}, false, {}, "required", "", "major Poisson ratio, in [-1, sqrt(E11 / E22))",
     W::plain, By::reader},
    number("material.density", kCoupled, ranges::density_kg_m3, "1550", "kg/m^3",
           "ply density (centrifugal stiffening; the frequency constraint needs it given)"),
    plain("material.strengths", T::block, kCoupled, "none", "ply strengths, for the failure-index constraints of `propopt optimize`"),
    number("material.strengths.Xt", kCoupled, ranges::modulus_pa, "required", "Pa", "tensile strength along the fibres"),
    number("material.strengths.Xc", kCoupled, ranges::modulus_pa, "required", "Pa", "compressive strength along the fibres"),
    number("material.strengths.Yt", kCoupled, ranges::modulus_pa, "required", "Pa", "tensile strength across the fibres"),
    number("material.strengths.Yc", kCoupled, ranges::modulus_pa, "required", "Pa", "compressive strength across the fibres"),
    number("material.strengths.S12", kCoupled, ranges::modulus_pa, "required", "Pa", "in-plane shear strength"),
    plain("material.strengths.notes", T::any, kCoupled, "none", "not read"),
    plain("material.notes", T::any, kCoupled, "none", "not read"),

    plain("metal", T::block, kCoupled, "optional", "the isotropic reference (\"metallic\", \"initial\") blade"),
    plain("metal.name", T::text, kCoupled, "aluminium alloy", "a name"),
    number("metal.E", kCoupled, ranges::modulus_pa, "7.1e+10", "Pa", "Young's modulus"),
    number("metal.nu", kCoupled, kPoisson, "0.33", "", "Poisson ratio"),
    number("metal.density", kCoupled, ranges::density_kg_m3, "2700", "kg/m^3", "density (centrifugal stiffening)"),
    plain("metal.notes", T::any, kCoupled, "none", "not read"),

    plain("laminate", T::block, kCoupled, "optional", "the composite blade's stacking sequence"),
    plain("laminate.stack", T::text, kCoupled, "[0/90/theta]s",
          "stacking sequence: angles in degrees or variable names, /-separated, s for symmetric"),
    plain("laminate.values", T::block, kCoupled, "every variable 0", "the values of the stack's variables"),
    number("laminate.values.<variable>", kCoupled, ranges::ply_angle_deg, "0", "deg", "the value of one variable of the stack"),
    words("laminate.order", kCoupled, "outer_first|midplane_first", "outer_first",
          "how the stack is read: the first listed ply on the outer face, or listed from the mid-plane out"),

    plain("structure", T::block, kCoupled, "optional", "the blade's plate model"),
    words("structure.chordwise_thickness", kCoupled, "uniform|parabolic|naca4", "naca4",
          "how the plate thickness varies across the chord (t_max = thickness_scale (t/c) c)"),
    number("structure.edge_thickness_fraction", kCoupled, kFractionOpenLow, "0.05", "", "floor of the local thickness, fraction of t_max"),
    number("structure.thickness_scale", kCoupled, kThicknessScale, "1", "", "multiplies the section thickness"),
    number("structure.pitch_axis_over_c", kCoupled, kPitchAxis, "0.3", "",
           "pitch (blade reference) axis, chord fraction from the leading edge"),
    count("structure.chord_elements", kCoupled, ranges::chord_elements, "4", "finite elements across the chord (the paper's 4)"),
    plain("structure.ply_thickness_fractions", T::numbers, kCoupled, "equal plies",
          "the thickness of each ply as a fraction of the laminate's, each in (0, 1], one per ply, summing to 1"),
    words("structure.twist_measure", kCoupled, "chord_slope|mean_rotation", "chord_slope",
          "how an element's elastic twist is read: least-squares slope across the chord, or the mean normal rotation"),
    words("structure.shear_integration", kCoupled, "selective|full", "selective", "Gauss rule of the transverse shear terms"),
    number("structure.shear_correction", kCoupled, kFractionOpenLow, "0.833333", "", "transverse shear correction factor (5/6)"),
    words("structure.solver", kCoupled, "banded_lapack|sparse_cholesky|banded_condensed", "banded_lapack",
          "the plate's linear solver (banded_condensed: element centre nodes condensed, equal to round-off)"),
    plain("structure.notes", T::any, kCoupled, "none", "not read"),

    plain("aeroelastic", T::block, kCoupled, "optional", "the fixed-point loop of the coupled analysis"),
    number("aeroelastic.tolerance_deg", kCoupled, kTwistTolerance, "0.0001", "deg",
           "converged when no element's twist changes by more than this in a pass"),
    count("aeroelastic.max_passes", kCoupled, ranges::loop_passes, "60", "passes of the loop before it is reported unconverged"),
    number("aeroelastic.relaxation", kCoupled, kRelaxation, "1", "", "(first) relaxation factor of the loop"),
    plain("aeroelastic.aitken", T::boolean, kCoupled, "true", "Aitken delta-squared acceleration"),
    number("aeroelastic.divergence_twist_deg", kCoupled, kDivergenceTwist, "30", "deg",
           "an elastic twist above this is aeroelastic divergence (exit 2)"),
    plain("aeroelastic.centrifugal_stiffening", T::boolean, kCoupled, "false",
          "adds the spanwise tension of the blade rotating at operating.rpm as plate prestress"),
    plain("aeroelastic.notes", T::any, kCoupled, "none", "not read"),

    plain("optimization", T::block, kCoupled, "optional", "the settings of `propopt optimize` and the reproduction"),
    plain("optimization.conmin", T::block, kCoupled, "CONMIN's defaults",
          "CONMIN's controls by legacy name (ITMAX, DELFUN, FDCH, ...; CONSTANTS as text), as the `options` of a problem file (docs/cli.md, `propopt conmin`)"),
    plain("optimization.conmin.<NAME>", T::number, kCoupled, "CONMIN's default", "one control (legacy name; CONMIN checks the value)"),
    {"optimization.start_deg", T::number_or_numbers, kCoupled, {}, ranges::ply_angle_deg, true, {}, false, {}, "0", "deg",
     "start of the free ply angles: one per free angle, or one number for every one", W::plain, By::table},
    number("optimization.objective_scale", kCoupled, kObjectiveScale, "1", "",
           "F = -objective_scale C_T (C_P, -eta); CONMIN's tests are relative, so only round-off changes", W::greater),
    words("optimization.angle_unit", kCoupled, "deg|rad", "deg", "the unit CONMIN sees the angles in (its FDCHM step is absolute)",
          By::reader),
    count("optimization.report_iprint", kCoupled, ranges::conmin_iprint, "3", "IPRINT of the legacy-format report (printing only)"),
    count("optimization.fd_threads", kCoupled, ranges::fd_threads, "0",
          "threads of the finite-difference gradient (0: one per variable, capped by the hardware)"),
    plain("optimization.constraints", T::blocks, kCoupled, "none (side constraints only)", "design constraints, each {\"type\": ...}"),
    words("optimization.constraints[].type", kCoupled, "tsai_wu|max_stress|tip_deflection|thrust|frequency", "required",
          "the constraint"),
    in_variant(number("optimization.constraints[].safety_factor", kCoupled, ranges::safety_factor, "1", "",
                      "the failure index is held at most 1 / safety_factor (tsai_wu, max_stress; needs material.strengths)", W::plain, By::reader),
               "tsai_wu|max_stress"),
    in_variant(number("optimization.constraints[].max_m", kCoupled, ranges::tip_deflection_m, "required", "m",
                      "the largest tip deflection", W::plain, By::reader),
               "tip_deflection"),
    in_variant(number("optimization.constraints[].min_CT", kCoupled, ranges::min_CT, "required", "",
                      "the least thrust coefficient, or \"metal\": the metal blade's at the same point", W::plain, By::reader),
               "thrust"),
    in_variant(number("optimization.constraints[].margin", kCoupled, ranges::frequency_margin, "0.1", "",
                      "first natural frequency at least (1 + margin) per_rev B n", W::plain, By::reader),
               "frequency"),
    in_variant(count("optimization.constraints[].per_rev", kCoupled, kPerRev, "1", "the multiple of the blade-passing frequency", W::plain, By::reader),
               "frequency"),
    plain("optimization.constraints[].notes", T::any, kCoupled, "none", "not read"),
};

bool in_variant_list(std::string_view list, std::string_view variant) {
  const auto forms = bar_list(list);
  return std::find(forms.begin(), forms.end(), variant) != forms.end();
}

}  // namespace

std::string_view CaseKey::name() const {
  const std::size_t dot = key.rfind('.');
  return dot == std::string_view::npos ? key : key.substr(dot + 1);
}

std::string_view CaseKey::parent() const {
  const std::size_t dot = key.rfind('.');
  return dot == std::string_view::npos ? std::string_view{} : key.substr(0, dot);
}

std::string CaseKey::allowed_text() const {
  if (has_range && wording == W::greater) return "> " + number_text(range.lo);
  if (has_range) return range.text();
  if (has_count) return count.text();
  return comma_list(words);
}

std::vector<std::string_view> bar_list(std::string_view list) {
  std::vector<std::string_view> out;
  for (std::size_t begin = 0; begin < list.size();) {
    const std::size_t end = std::min(list.find('|', begin), list.size());
    out.push_back(list.substr(begin, end - begin));
    begin = end + 1;
  }
  return out;
}

std::string comma_list(std::string_view list) {
  std::string out;
  for (const std::string_view item : bar_list(list)) out += (out.empty() ? "" : ", ") + std::string(item);
  return out;
}

std::span<const CaseKey> case_keys() { return kKeys; }

const CaseKey& case_key(std::string_view key) {
  for (const CaseKey& k : kKeys)
    if (k.key == key) return k;
  throw std::logic_error("the case key table (app/coupling/src/case_keys.cpp) has no key " + std::string(key));
}

std::set<std::string> keys_of_block(std::string_view block, unsigned format, std::string_view variant) {
  std::set<std::string> out;
  for (const CaseKey& k : kKeys)
    if (k.parent() == block && (k.formats & format) && (k.variant.empty() || variant.empty() || in_variant_list(k.variant, variant)))
      out.emplace(k.name());
  return out;
}

void check_key_value(const CaseKey& key, double v, const std::string& what) {
  if (!key.has_range) throw std::logic_error("case key " + std::string(key.key) + " has no range");
  if (key.range.contains(v)) return;
  switch (key.wording) {
    case W::unit_after_key:
      throw InputError(what + " (" + std::string(key.unit) + ") must be in " + key.range.text() + " (got " + number_text(v) + ")");
    case W::precise:
      throw InputError(what + " must be in " + key.range.text() + (key.unit.empty() ? "" : " " + std::string(key.unit)) +
                       " (got " + precise_number_text(v) + ")");
    case W::greater:
      throw InputError(what + " must be > " + number_text(key.range.lo) + " (got " + precise_number_text(v) + ")");
    case W::plain:
    case W::dots:
      break;
  }
  check_range(key.range, v, what);
}

void check_key_count(const CaseKey& key, long long v, const std::string& what) {
  if (!key.has_count) throw std::logic_error("case key " + std::string(key.key) + " has no counts");
  if (key.count.contains(v)) return;
  if (key.wording == W::dots)
    throw InputError(what + " must be in " + std::to_string(key.count.lo) + ".." + std::to_string(key.count.hi) + " (got " +
                     std::to_string(v) + ")");
  check_count(key.count, v, what);
}

}  // namespace propopt
