// The coupled aeroelastic analysis (aeroelastic.hpp): the loop of the paper's Fig. 2.
#include "propopt/coupling/aeroelastic.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "propopt/base/input_ranges.hpp"
#include "propopt/common/output_text.hpp"
#include "propopt/coupling/aeroelastic_loop.hpp"
#include "propopt/coupling/blade_structure.hpp"
#include "propopt/coupling/stop_check.hpp"

namespace propopt {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string describe(const Case& c, const OperatingCondition& op, std::span<const double> plies) {
  propopt_common::OutputText s;
  s << (plies.empty() ? std::string("metal blade") : "laminate " + format_stack(plies)) << " at J = " << op.J
    << ", beta75 = " << op.beta75_deg << " deg, " << c.operating.rpm << " rpm";
  return s.str();
}

// Every library exception of one pass, translated to the app's error kinds.
template <class F>
auto translated(const std::string& context, F&& f) {
  try {
    return f();
  } catch (const InputError&) {
    throw;
  } catch (const AnalysisError&) {
    throw;
  } catch (const Interrupted&) {  // a stop inside the model's assembly (stop_check.hpp)
    throw;
  } catch (const fem::SingularStiffness& e) {
    throw AnalysisError(context + ": singular plate stiffness: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(context + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw AnalysisError(context + ": " + e.what());
  }
}

void validate(const OperatingCondition& op) {
  if (!ranges::analysis_advance_ratio.contains(op.J))
    throw InputError("J must be in " + ranges::analysis_advance_ratio.text() + " (got " + number_text(op.J) + ")");
  if (!ranges::analysis_beta75_deg.contains(op.beta75_deg))
    throw InputError("beta75 must be in " + ranges::analysis_beta75_deg.text() + " degrees (got " +
                     number_text(op.beta75_deg) + ")");
}

}  // namespace

struct CoupledAnalysis::Impl {
  Case config;
  std::shared_ptr<const BladeGeometry> geometry;
  std::shared_ptr<const BladeStructure> metal;

  std::shared_ptr<const BladeStructure> build(std::span<const double> plies, const fem::Material& material,
                                              double density, fem::Layup layup, const RunOptions& options) const {
    fem::PlateSettings settings = config.structure.plate;
    if (!settings.monitor) settings.monitor = stop_check_monitor();  // a large blade's assembly stops on a signal
    settings.zero_bending_twisting_coupling = options.zero_bending_twisting_coupling;
    // Centrifugal stiffening: the spanwise tension of the rotating blade at operating.rpm adds
    // the geometric stiffness int N_x w,x dw,x dA (off by default: the paper does not mention it).
    if (config.aeroelastic.centrifugal_stiffening)
      settings.prestress_nx = centrifugal_prestress(geometry, density, 2.0 * std::numbers::pi * config.operating.rpm / 60.0);
    fem::PlateModel model = geometry->factor(material, layup, settings);
    return std::make_shared<const BladeStructure>(geometry, std::move(model), config.structure.twist_measure,
                                                  std::vector<double>(plies.begin(), plies.end()));
  }
};

CoupledAnalysis::CoupledAnalysis(const Case& c) {
  c.validate();
  auto impl = std::make_unique<Impl>();
  impl->config = c;
  translated("blade model", [&] {
    impl->geometry = std::make_shared<const BladeGeometry>(c.propeller, c.structure, c.analysis.elements);
    impl->metal = impl->build({}, c.metal.material(), c.metal.density, fem::Layup::single_layer(), {});
    return 0;
  });
  impl_ = std::move(impl);
}

CoupledAnalysis::~CoupledAnalysis() = default;
CoupledAnalysis::CoupledAnalysis(CoupledAnalysis&&) noexcept = default;
CoupledAnalysis& CoupledAnalysis::operator=(CoupledAnalysis&&) noexcept = default;

const Case& CoupledAnalysis::config() const { return impl_->config; }

std::shared_ptr<const BladeStructure> CoupledAnalysis::structure(std::span<const double> ply_angles_deg,
                                                                 const RunOptions& options) const {
  if (ply_angles_deg.empty()) throw InputError("laminate: no plies");
  for (const double a : ply_angles_deg)
    if (!std::isfinite(a)) throw InputError("laminate: ply angle is not a number");
  const auto& fractions = impl_->config.structure.ply_thickness_fractions;
  if (!fractions.empty() && fractions.size() != ply_angles_deg.size())
    throw InputError("laminate " + format_stack(ply_angles_deg) + " has " + std::to_string(ply_angles_deg.size()) +
                     " plies but structure.ply_thickness_fractions has " + std::to_string(fractions.size()));
  fem::Layup layup{std::vector<double>(ply_angles_deg.begin(), ply_angles_deg.end()), fractions};
  return translated("laminate " + format_stack(ply_angles_deg),
                    [&] { return impl_->build(ply_angles_deg, impl_->config.material, impl_->config.material_density, layup, options); });
}

std::shared_ptr<const BladeStructure> CoupledAnalysis::metal_structure() const { return impl_->metal; }

CoupledResult CoupledAnalysis::run(std::span<const double> ply_angles_deg, const OperatingCondition& op,
                                   const RunOptions& options) const {
  const auto start = std::chrono::steady_clock::now();
  CoupledResult r = run(*structure(ply_angles_deg, options), op);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

CoupledResult CoupledAnalysis::run_metal(const OperatingCondition& op) const { return run(*impl_->metal, op); }

CoupledResult CoupledAnalysis::run_rigid(const OperatingCondition& op) const {
  validate(op);
  const Case& c = impl_->config;
  bem::Propeller p = c.propeller;
  p.beta75_deg = op.beta75_deg;
  const auto perf = translated(describe(c, op, {}), [&] {
    return bem::analyze(p, bem::blade_elements(p, c.analysis.elements), *c.airfoil, c.operating.at(op.J), c.analysis);
  });
  CoupledResult r;
  r.op = op;
  r.CT = r.CT_rigid = perf.CT;
  r.CP = r.CP_rigid = perf.CP;
  r.eta = r.eta_rigid = perf.eta;
  r.eta_meaningful = perf.eta_meaningful;
  r.converged = true;
  r.thrust_N = perf.T;
  r.power_W = perf.P;
  for (const auto& e : perf.elements) {
    r.r_over_R.push_back(e.r / p.radius());
    r.twist_deg.push_back(0.0);
    r.deflection_m.push_back(0.0);
  }
  return r;
}

CoupledResult CoupledAnalysis::run(const BladeStructure& blade, const OperatingCondition& op) const {
  const auto start = std::chrono::steady_clock::now();
  validate(op);
  const Case& c = impl_->config;
  const std::string context = describe(c, op, blade.ply_angles_deg());
  bem::Propeller p = c.propeller;
  p.beta75_deg = op.beta75_deg;
  const bem::OperatingPoint point = c.operating.at(op.J);
  const auto elements = translated(context, [&] { return bem::blade_elements(p, c.analysis.elements); });
  const int n = static_cast<int>(elements.size());
  auto aero = [&](const Eigen::VectorXd& twist_deg) {
    std::vector<double> twist_rad(static_cast<std::size_t>(n));
    for (int e = 0; e < n; ++e) twist_rad[static_cast<std::size_t>(e)] = twist_deg[e] * kDeg;
    return translated(context, [&] { return bem::analyze(p, elements, *c.airfoil, point, c.analysis, twist_rad); });
  };

  const bem::Performance rigid = aero(Eigen::VectorXd::Zero(n));
  if (!(rigid.CT > 0.0)) {
    std::ostringstream s;
    s << "operating point J = " << op.J << ": the rigid blade produces no thrust (C_T = " << rigid.CT
      << ") at beta75 = " << op.beta75_deg << " deg; choose a smaller J or a larger beta75";
    throw NoThrustError(s.str());
  }

  // One pass of Fig. 2: BEM at the current twist -> section loads -> plate solve -> new twist.
  ElasticState last;
  std::vector<SectionLoad> loads(static_cast<std::size_t>(n));
  const FixedPointMap pass = [&](const Eigen::VectorXd& twist_deg) {
    const bem::Performance perf = aero(twist_deg);
    for (int e = 0; e < n; ++e)
      loads[static_cast<std::size_t>(e)] = section_load(perf.elements[static_cast<std::size_t>(e)], c.structure.pitch_axis_over_c);
    last = translated(context, [&] { return blade.respond(loads); });
    Eigen::VectorXd next(n);
    for (int e = 0; e < n; ++e) next[e] = last.twist_rad[static_cast<std::size_t>(e)] / kDeg;
    return next;
  };
  FixedPointSettings loop;
  loop.tolerance = c.aeroelastic.tolerance_deg;
  loop.max_passes = c.aeroelastic.max_passes;
  loop.relaxation = c.aeroelastic.relaxation;
  loop.aitken = c.aeroelastic.aitken;
  loop.divergence_limit = c.aeroelastic.divergence_twist_deg;

  FixedPointResult fixed;
  try {
    fixed = solve_fixed_point(pass, Eigen::VectorXd::Zero(n), loop);
  } catch (const FixedPointDivergence& e) {
    throw DivergenceError("aeroelastic divergence of the " + context + ": " + e.what() +
                          " (twist in deg, limit aeroelastic.divergence_twist_deg): the elastic twist grows without "
                          "bound; lower operating.rpm (--rpm) or stiffen the blade");
  } catch (const FixedPointNonConvergence& e) {
    throw NonConvergenceError("the aeroelastic loop of the " + context + " did not converge: " + e.what() +
                              " deg (raise aeroelastic.max_passes or lower aeroelastic.relaxation)");
  } catch (const FixedPointNotFinite& e) {
    throw AnalysisError("the aeroelastic loop of the " + context + ": " + e.what());
  }

  const bem::Performance deformed = aero(fixed.x);
  if (!std::isfinite(deformed.CT) || !std::isfinite(deformed.CP))
    throw AnalysisError("the " + context + " gave non-finite C_T or C_P");
  CoupledResult r;
  r.op = op;
  r.ply_angles_deg = blade.ply_angles_deg();
  r.CT = deformed.CT;
  r.CP = deformed.CP;
  r.eta = deformed.eta;
  r.eta_meaningful = deformed.eta_meaningful;
  r.CT_rigid = rigid.CT;
  r.CP_rigid = rigid.CP;
  r.eta_rigid = rigid.eta;
  r.converged = true;
  r.passes = fixed.passes;
  r.loop_gain = fixed.gain;
  r.thrust_N = deformed.T;
  r.power_W = deformed.P;
  for (int e = 0; e < n; ++e) {
    r.twist_deg.push_back(fixed.x[e]);
    r.deflection_m.push_back(last.deflection_m[static_cast<std::size_t>(e)]);
    r.r_over_R.push_back(elements[static_cast<std::size_t>(e)].r / p.radius());
    const SectionLoad converged = section_load(deformed.elements[static_cast<std::size_t>(e)], c.structure.pitch_axis_over_c);
    r.section_force_N.push_back(converged.force_N);
    r.section_moment_Nm.push_back(converged.moment_Nm);
  }
  r.tip_twist_deg = r.twist_deg.back();
  r.tip_deflection_m = r.deflection_m.back();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace propopt
