// propopt analyze: one coupled aeroelastic analysis (the paper's Fig. 2) -> DIR/result.json.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/cli/case_options.hpp"
#include "propopt/cli/commands.hpp"
#include "propopt/common/printable.hpp"
#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/runtime/atomic_output.hpp"
#include "propopt/studies/sweep/sweep.hpp"

namespace propopt {
namespace {

struct AnalyzeOptions {
  CaseOptions case_options;
  std::string out;
  std::optional<double> J, beta75;
  std::string values;  // values of the laminate variables, comma list in order
  bool metal = false;
};

nlohmann::json per_element(const CoupledResult& r) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t e = 0; e < r.twist_deg.size(); ++e)
    list.push_back({{"r_over_R", r.r_over_R[e]}, {"twist_deg", r.twist_deg[e]}, {"deflection_m", r.deflection_m[e]}});
  return list;
}

nlohmann::json summary(const CoupledResult& r) {
  return {{"CT", r.CT}, {"CP", r.CP}, {"eta", r.eta}, {"eta_meaningful", r.eta_meaningful}, {"converged", r.converged},
          {"passes", r.passes}, {"tip_twist_deg", r.tip_twist_deg}, {"tip_deflection_m", r.tip_deflection_m}};
}

nlohmann::json result_json(const Case& c, const CoupledResult& r, const CoupledResult& metal,
                           const std::optional<CoupledResult>& uncoupled) {
  nlohmann::json j = summary(r);
  j["blade"] = r.ply_angles_deg.empty() ? "metal" : "composite";
  j["case"] = c.file.filename().string();
  j["laminate"] = r.ply_angles_deg.empty() ? c.metal.name : format_stack(r.ply_angles_deg);
  j["ply_angles_deg"] = r.ply_angles_deg;
  j["operating"] = {{"J", r.op.J}, {"beta75_deg", r.op.beta75_deg}, {"rpm", c.operating.rpm}, {"rho", c.operating.rho},
                    {"V_m_per_s", r.op.J * c.operating.rpm / 60.0 * c.propeller.diameter}};
  j["rigid"] = {{"CT", r.CT_rigid}, {"CP", r.CP_rigid}, {"eta", r.eta_rigid}};
  j["metal"] = summary(metal);
  j["metal"]["name"] = c.metal.name;
  if (uncoupled) {
    // The mechanism split: with D16 = D26 = 0 only the offset of the centre of pressure from the
    // pitch axis twists the blade; the rest of the twist is the bending-twisting coupling's.
    j["mechanisms"] = {{"coupling_zeroed", summary(*uncoupled)},
                       {"tip_twist_offset_deg", uncoupled->tip_twist_deg},
                       {"tip_twist_coupling_deg", r.tip_twist_deg - uncoupled->tip_twist_deg}};
  }
  j["thrust_N"] = r.thrust_N;
  j["power_W"] = r.power_W;
  j["loop_gain"] = r.loop_gain;
  j["seconds"] = r.seconds;
  j["twist_deg"] = r.twist_deg;
  j["deflection_m"] = r.deflection_m;
  j["r_over_R"] = r.r_over_R;
  j["elements"] = per_element(r);
  return j;
}

void print(const CoupledResult& r, const char* what) {
  std::cout << std::setprecision(5) << what << ": C_T " << r.CT << "  C_P " << r.CP << "  eta " << r.eta
            << "  (rigid " << r.CT_rigid << ' ' << r.CP_rigid << ' ' << r.eta_rigid << ")  tip twist " << r.tip_twist_deg
            << " deg  passes " << r.passes << '\n';
}

void analyze(const AnalyzeOptions& o) {
  const Case c = o.case_options.load();
  OutputDir out(o.out);  // the inputs read: locks --out before the run; nothing reaches it before commit()
  OperatingCondition op = c.default_condition();
  if (o.J) check_range(ranges::analysis_advance_ratio, op.J = *o.J, "--J");
  if (o.beta75) check_range(ranges::analysis_beta75_deg, op.beta75_deg = *o.beta75, "--beta75 (degrees)");
  std::vector<double> plies;
  if (!o.metal) {
    std::vector<double> values = c.laminate_values;
    if (!o.values.empty()) values = parse_value_list(o.values, "--values");
    for (const double v : values)
      if (!ranges::ply_angle_deg.contains(v))
        throw InputError("--values: " + number_text(v) + " is outside " + ranges::ply_angle_deg.text() + " degrees");
    plies = c.laminate.ply_angles(values);
  }
  const CoupledAnalysis analysis(c);
  const nlohmann::json j = divergence_is_bad_input([&] {
    const CoupledResult metal = analysis.run_metal(op);
    if (o.metal) return result_json(c, metal, metal, std::nullopt);
    const CoupledResult composite = analysis.run(plies, op);
    const CoupledResult uncoupled = analysis.run(plies, op, RunOptions{true});
    print(composite, "composite");
    print(uncoupled, "D16 = D26 = 0");
    print(metal, "metal");
    return result_json(c, composite, metal, uncoupled);
  });
  if (o.metal) print(analysis.run_metal(op), "metal");
  out.write("result.json", j.dump(2) + "\n");
  out.commit();
  std::cout << "wrote " << propopt_common::printable((std::filesystem::path(o.out) / "result.json").string()) << '\n';
}

}  // namespace

void register_analyze_command(CLI::App& app) {
  auto opts = std::make_shared<AnalyzeOptions>();
  auto* cmd = app.add_subcommand("analyze", "coupled aeroelastic analysis of one blade at one operating point -> DIR/result.json");
  opts->case_options.add_to(*cmd);
  cmd->add_option("--out", opts->out, "output folder (result.json)")->required();
  cmd->add_option("--J", opts->J, "advance ratio (default: first operating.J of the case)");
  cmd->add_option("--beta75", opts->beta75, "blade angle at 0.75 R, deg (default: propeller.beta75_deg)");
  cmd->add_option("--values", opts->values, "values of the laminate's variables in order, e.g. 30 or -31.1,-7.59");
  cmd->add_flag("--metal", opts->metal, "analyze the isotropic reference (metal) blade instead");
  cmd->callback([opts] { analyze(*opts); });
}

}  // namespace propopt
