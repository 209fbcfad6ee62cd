// API-STATUS: stable
// The typed input of the coupled aeroelastic analysis: propeller, section model, operating state,
// materials, laminate, structure and loop settings. app/io/case_formats/include/propopt/case_formats/case_file.hpp reads it from a case file.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bem/bem.hpp"
#include "fem/fem.hpp"
#include "propopt/coupling/laminate_spec.hpp"
#include "propopt/coupling/ply_order.hpp"

namespace propopt {

// The dimensional operating state: rotational speed, air density and viscosity, and the advance
// ratios of the case ("operating" block: {"rpm", "rho", "kinematic_viscosity", "J": number or list}).
struct OperatingBlock {
  double rpm = 0.0;
  double rho = 1.225;
  double kinematic_viscosity = 1.46e-5;
  std::vector<double> J;  // at least one, each > 0
  bem::OperatingPoint at(double J_value) const { return {J_value, rpm, rho, kinematic_viscosity}; }
};

// The operating point varied by sweeps and optimizations; the dimensional speed (rpm, rho) is in
// Case::operating.
struct OperatingCondition {
  double J;
  double beta75_deg;
};

// How the local plate thickness varies across the chord; t_max = thickness_scale * (t/c) * c.
enum class ChordwiseThickness {
  uniform,    // t_max everywhere (stiffest: a slab)
  parabolic,  // t_max * 4 xi (1 - xi), xi = chord fraction from the leading edge (max at mid-chord)
  naca4,      // the NACA four-digit thickness form, max at 30 % chord (Clark Y-like)
};
const char* to_string(ChordwiseThickness shape);
// The shape named as to_string names it; InputError "<field> must be one of uniform, parabolic,
// naca4 (got "x")" otherwise.
ChordwiseThickness chordwise_thickness_from(const std::string& name, const std::string& field);

// How the elastic twist of a blade element is read from the plate solution at its mid-span row.
enum class TwistMeasure {
  chord_slope,    // least-squares slope dw/dy of the deflection across the chord
  mean_rotation,  // mean of -phi_y (the normal's rotation) over the row's evenly spaced nodes
};

struct StructureSettings {
  ChordwiseThickness chordwise_thickness = ChordwiseThickness::naca4;
  double edge_thickness_fraction = 0.05;  // floor of the local thickness, fraction of t_max (> 0)
  double thickness_scale = 1.0;           // multiplies the section thickness (sensitivity study)
  double pitch_axis_over_c = 0.30;        // pitch (blade reference) axis, chord fraction from the LE
  int chord_elements = 4;                 // finite elements across the chord (the paper's 4)
  std::vector<double> ply_thickness_fractions;  // empty = equal plies (one entry per ply otherwise)
  TwistMeasure twist_measure = TwistMeasure::chord_slope;
  fem::PlateSettings plate;               // shear integration, shear correction, solver
};

struct AeroelasticSettings {
  double tolerance_deg = 1e-4;         // on the largest change of a blade element's twist per pass
  int max_passes = 60;
  double relaxation = 1.0;             // (first) relaxation factor of the fixed-point loop
  bool aitken = true;                  // Aitken delta-squared acceleration
  double divergence_twist_deg = 30.0;  // an elastic twist above this is aeroelastic divergence
  // Spanwise membrane prestress of the rotating blade (geometric stiffness, blade_structure.hpp
  // centrifugal_force): off by default, the paper does not mention it.
  bool centrifugal_stiffening = false;
};

struct MetalBlade {
  std::string name = "aluminium alloy";
  double E = 71.0e9;  // Pa
  double nu = 0.33;
  double density = 2700.0;  // kg/m^3 (aluminium alloy), for centrifugal stiffening only
  fem::Material material() const { return fem::Material::isotropic(E, nu); }
};

// The lift of least drag of the drag polar ("airfoil.cd_polar_cl0") unless a case sets it: the
// shipped Clark Y table's own (its drag is cd0 + 0.01 (cl - 0.3)^2 while attached; ASSUMPTIONS.md).
inline constexpr double kDefaultCdPolarCl0 = 0.3;

struct Case {
  std::filesystem::path file;  // the case file read (empty for a case built in code)
  bem::Propeller propeller;
  std::shared_ptr<const bem::SectionModel> airfoil;  // the section model the analysis uses
  // The section data as read, and the "airfoil.cd_scale" and the drag polar "airfoil.cd_polar_k",
  // "airfoil.cd_polar_cl0" that wrap it into `airfoil` (set_cd_scale, set_cd_polar): the analysis
  // uses cd = cd_scale cd(data) + k (cl - cl0)^2 (k = 0: no polar term, the data's shape).
  std::shared_ptr<const bem::SectionModel> airfoil_unscaled;
  std::optional<double> cd_scale;
  double cd_polar_k = 0.0;
  double cd_polar_cl0 = kDefaultCdPolarCl0;
  OperatingBlock operating;    // rpm, rho, kinematic viscosity, J list
  bem::AnalysisSettings analysis;
  fem::Material material;      // the composite ply
  double material_density = 1550.0;  // kg/m^3 of the composite ("material.density"; carbon/epoxy)
  bool material_density_given = false;  // the file gave it (the design constraints need a real one, not the default)
  MetalBlade metal;            // the reference ("metallic", "initial") blade
  LaminateSpec laminate;       // default "[0/90/theta]s", read in ply_order
  std::string laminate_stack = "[0/90/theta]s";  // "laminate.stack" as written (before ply_order)
  PlyOrder ply_order = PlyOrder::outer_first;  // "laminate.order": how every stack of this case is read
  std::vector<double> laminate_values;  // one per laminate variable (default 0)
  StructureSettings structure;
  AeroelasticSettings aeroelastic;

  // J = operating.J[0], beta75 = propeller.beta75_deg (15 if absent).
  OperatingCondition default_condition() const;
  std::vector<double> ply_angles() const { return laminate.ply_angles(laminate_values); }
  // A stacking sequence of this case (e.g. a table's "[0/90/theta1/theta2]s"), read in ply_order.
  LaminateSpec stack(std::string_view text) const { return with_ply_order(parse_laminate(text), ply_order); }
  void validate() const;  // throws InputError naming the field

  // Typed edits (case_settings.hpp edits by key): the stack as written, read in ply_order, with
  // every laminate variable at 0; the ply order of the written stack; the drag scale of the section.
  void set_laminate(std::string_view stack_text);
  // The index of laminate variable `name` ("theta"); InputError "unknown key <key_path>: the stack
  // ... has no such variable" otherwise (key_path: how the case file names it).
  std::size_t laminate_variable_index(const std::string& name, const std::string& key_path) const;
  void set_ply_order(PlyOrder order);
  void set_cd_scale(double scale);
  void set_cd_polar(double k, double cl0);

 private:
  // `airfoil` from airfoil_unscaled, cd_scale and the polar (InputError naming `key` if bem rejects it).
  void wrap_airfoil(const std::string& key);
};

}  // namespace propopt
