#include "propopt/studies/paper/variants.hpp"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "propopt/base/errors.hpp"
#include "propopt/common/number_text.hpp"
#include "propopt/studies/paper/comparison.hpp"

namespace propopt {
namespace {

// A hypothesis value as variants.csv writes it: a name as is, a number or a switch as JSON ("-2.0").
std::string value_json_text(const SettingValue& value) {
  if (const std::string* name = std::get_if<std::string>(&value)) return *name;
  return std::visit([](const auto& v) { return nlohmann::json(v).dump(); }, value);
}

std::vector<VariantDefinition> make_catalogue() {
  const std::vector<std::string> chord_and_drag{"chord_scale", "cd_scale"};
  std::vector<VariantDefinition> v;
  v.push_back({"proxy",
               "the documented proxy (Navy 5868-9, NACA TR 640) as drawn: plies listed outer face first, blade angle "
               "on the section data's datum, momentum inflow, NACA 4-digit chordwise thickness, 1000 rpm",
               {}, {}, "", FitTargets::none});
  v.push_back({"calibrated",
               "a narrower blade with a lumped section loss: chord scale and section drag scale fitted",
               {}, chord_and_drag, "", FitTargets::metal_values});
  v.push_back({"chord_line_datum",
               "the paper's beta is measured from the chord line, the section data from the Clark Y's flat face "
               "(chord line 2.0 deg nose-up of the face): every blade angle 2.0 deg lower; chord and drag fitted",
               {{"propeller.datum_offset_deg", -2.0}}, chord_and_drag, "", FitTargets::metal_values});
  v.push_back({"midplane_first",
               "[0/90/theta]s listed from the mid-plane out (theta on the faces); chord and drag fitted",
               {{"laminate.order", std::string("midplane_first")}}, chord_and_drag, "", FitTargets::metal_values});
  v.push_back({"figure5_band",
               "chord and drag fitted to the metal values, then the plate thickness scale (the blade's "
               "flexibility) fitted to Fig. 5's composite C_T band",
               {}, chord_and_drag, "thickness_scale", FitTargets::metal_values_then_figure5_band});
  v.push_back({"figure5_metal",
               "chord and drag fitted to the metal values and to Fig. 5's metallic C_T at J = 0.45 and 0.55 "
               "(the metal blade's thrust against J)",
               {}, chord_and_drag, "", FitTargets::metal_values_and_figure5_metal});
  return v;
}

}  // namespace

const char* to_string(FitTargets targets) {
  switch (targets) {
    case FitTargets::none: return "none";
    case FitTargets::metal_values: return "metal_values";
    case FitTargets::metal_values_then_figure5_band: return "metal_values_then_figure5_band";
    case FitTargets::metal_values_and_figure5_metal: return "metal_values_and_figure5_metal";
  }
  return "?";
}

const std::vector<VariantDefinition>& variant_catalogue() {
  static const std::vector<VariantDefinition> catalogue = make_catalogue();
  return catalogue;
}

std::string variant_names() {
  std::string names;
  for (const auto& v : variant_catalogue()) names += (names.empty() ? "" : ", ") + v.name;
  return names;
}

std::vector<std::string> variant_catalogue_names() {
  std::vector<std::string> names;
  for (const auto& v : variant_catalogue()) names.push_back(v.name);
  return names;
}

const VariantDefinition& variant_named(const std::string& name) {
  for (const auto& v : variant_catalogue())
    if (v.name == name) return v;
  throw InputError("--variants: '" + name + "' is not one of " + variant_names());
}

std::vector<PublishedNumber> fit_target_numbers(const VariantDefinition& v, const PaperTables& paper) {
  std::vector<PublishedNumber> out;
  if (v.targets == FitTargets::none) return out;
  // The metal blade's C_T and C_P at the two reference states (calibration.hpp paper_metal_targets).
  for (const std::string table : {"2", "3"})
    for (const std::string objective : {"max C_T", "min C_P"}) {
      const PaperRow& row = paper.optimization(table, objective);
      if (!row.initial) throw InputError("paper-tables.csv: table " + table + " " + objective + " has no initial value");
      out.push_back({table, objective, "initial", *row.initial});
    }
  if (v.targets == FitTargets::metal_values_and_figure5_metal)
    for (const auto& target : paper_figure5_metal_targets(paper))
      out.push_back({"fig5", "metallic C_T", figure5_quantity(target.op.J), target.CT});
  if (v.targets == FitTargets::metal_values_then_figure5_band)
    for (const PaperRow* r : paper.figure5()) {
      if (r->objective.find("composite") == std::string::npos || !r->optimum) continue;
      out.push_back({"fig5", r->objective, figure5_quantity(r->J), *r->optimum});
    }
  return out;
}

std::vector<CalibrationTarget> variant_calibration_targets(const VariantDefinition& v, const PaperTables& paper) {
  if (v.targets == FitTargets::none) return {};
  std::vector<CalibrationTarget> targets = paper_metal_targets(paper);
  if (v.targets == FitTargets::metal_values_and_figure5_metal)
    for (const auto& t : paper_figure5_metal_targets(paper)) targets.push_back(t);
  return targets;
}

std::vector<DeterminedNumber> determined_numbers(const VariantDefinition& v, const PaperTables& paper,
                                                 double table1_beta75_deg) {
  std::vector<DeterminedNumber> out;
  if (v.targets == FitTargets::none) return out;
  // States whose metal C_T and C_P are fit targets: (J, beta75) of Tables 2 and 3.
  std::vector<std::pair<double, double>> states;
  for (const std::string table : {"2", "3"}) {
    const PaperRow& row = paper.optimization(table, "max C_T");
    states.emplace_back(row.J, row.beta075_deg.value_or(NAN));
  }
  for (const PaperRow& row : paper.rows) {
    if (row.table != "1" && row.table != "2" && row.table != "3") continue;
    const double beta = row.table == "1" ? table1_beta75_deg : row.beta075_deg.value_or(NAN);
    for (const auto& [J, b] : states)
      if (std::abs(row.J - J) < 1e-9 && std::abs(beta - b) < 1e-9) {
        out.push_back({row.table, row.objective, "initial"});
        break;
      }
  }
  return out;
}

std::string settings_text(const VariantDefinition& v) {
  std::string s;
  for (const auto& h : v.settings)
    s += (s.empty() ? "" : "; ") + h.key + "=" + value_json_text(h.value);
  for (const auto& f : v.fitted) s += (s.empty() ? "" : "; ") + f + "=fitted";
  if (!v.flexibility_parameter.empty()) s += (s.empty() ? "" : "; ") + v.flexibility_parameter + "=fitted";
  return s.empty() ? "the case as given" : s;
}

std::string fit_targets_text(const VariantDefinition& v, const PaperTables& paper) {
  std::string s;
  for (const auto& n : fit_target_numbers(v, paper)) {
    s += (s.empty() ? "" : "; ") +
         ("table " + n.table + " " + n.objective + " " + n.quantity + " " + propopt_common::shown_number(n.value));
  }
  return s.empty() ? "none" : s;
}

}  // namespace propopt
