// API-STATUS: stable
// The coupled aeroelastic analysis of the paper's Fig. 2: blade element loads from the current
// section angles -> plate loads (resultant and moment about the pitch axis exact) -> plate solve
// -> elastic twist per blade element -> new section angles, until the twist stops changing.
// The plate is factored once per laminate; every pass of the loop only back-substitutes.
//
// Orientation (blade_structure.hpp): plate x along the span from the hub radius (clamped) to the
// tip, +y toward the LEADING edge, +z toward the suction (thrust) side. Ply angles are measured
// from the span axis toward the leading edge; twist is nose-up positive (increases beta).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "propopt/base/errors.hpp"
#include "propopt/coupling/case.hpp"

namespace propopt {

// The loop found the twist growing without bound (static aeroelastic divergence). The command
// line reports it as bad input (exit 2: the case is beyond its divergence speed).
struct DivergenceError : AnalysisError {
  using AnalysisError::AnalysisError;
};
// The loop reached its pass limit without converging or diverging.
struct NonConvergenceError : AnalysisError {
  using AnalysisError::AnalysisError;
};
// The rigid blade produces no thrust at this operating point (J too high for the blade angle).
struct NoThrustError : InputError {
  using InputError::InputError;
};

struct CoupledResult {
  double CT = 0, CP = 0, eta = 0;  // deformed blade
  bool eta_meaningful = false;
  double CT_rigid = 0, CP_rigid = 0, eta_rigid = 0;  // the same blade, no deformation
  bool converged = false;
  int passes = 0;              // plate solves (= BEM analyses of the deformed blade)
  double tip_twist_deg = 0;    // of the outermost blade element
  double tip_deflection_m = 0;
  std::vector<double> twist_deg, deflection_m, r_over_R;  // per blade element (mid-span)
  double thrust_N = 0, power_W = 0;  // deformed blade, all blades
  double loop_gain = 0;        // |change| ratio of the last two passes (near 1: close to divergence)
  double seconds = 0;          // wall time of this run
  std::vector<double> ply_angles_deg;  // empty for the metal blade
  // The converged state's section loads per blade element (normal force N, moment about the pitch
  // axis N m, as SectionLoad of blade_structure.hpp): what the ply stresses are computed under.
  std::vector<double> section_force_N, section_moment_Nm;
  OperatingCondition op{0, 0};
};

struct RunOptions {
  bool zero_bending_twisting_coupling = false;  // D16 = D26 = 0: isolates the offset mechanism
};

class BladeStructure;  // the factored plate of one laminate (blade_structure.hpp)

class CoupledAnalysis {
 public:
  explicit CoupledAnalysis(const Case& c);  // mesh, load transfer, metal blade: once per case
  ~CoupledAnalysis();
  CoupledAnalysis(CoupledAnalysis&&) noexcept;
  CoupledAnalysis& operator=(CoupledAnalysis&&) noexcept;

  // Composite blade with the given full ply stack (bottom to top, degrees). Thread-safe (const, no
  // shared mutable state). Throws DivergenceError / NonConvergenceError / AnalysisError (NaN,
  // singular stiffness), NoThrustError for a J with no rigid-blade thrust, InputError for bad input.
  CoupledResult run(std::span<const double> ply_angles_deg, const OperatingCondition& op,
                    const RunOptions& options = {}) const;
  // The isotropic reference blade (the paper's "metallic" / "initial" values).
  CoupledResult run_metal(const OperatingCondition& op) const;

  // For many operating points on one laminate (sweeps): factor once, then run each point.
  std::shared_ptr<const BladeStructure> structure(std::span<const double> ply_angles_deg,
                                                  const RunOptions& options = {}) const;
  std::shared_ptr<const BladeStructure> metal_structure() const;
  CoupledResult run(const BladeStructure& blade, const OperatingCondition& op) const;
  // The rigid blade alone (no plate solve).
  CoupledResult run_rigid(const OperatingCondition& op) const;

  const Case& config() const;

 private:
  struct Impl;
  std::unique_ptr<const Impl> impl_;
};

}  // namespace propopt
