// The table of case keys (app/coupling/include/propopt/coupling/case_keys.hpp) against the readers it describes: every key of
// the shipped cases is in it, a key not in it is refused, every range and default it gives is the one
// the reader (or bem, fem below it) applies, and docs/case-format.md is the page written from it.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "input_error_message.hpp"
#include "propopt/base/errors.hpp"
#include "propopt/case_formats/bem_case.hpp"
#include "propopt/case_formats/case_file.hpp"
#include "propopt/case_formats/optimize_settings.hpp"
#include "propopt/coupling/case_keys.hpp"
#include "propopt/coupling/case_settings.hpp"
#include "propopt/formats/csv.hpp"  // number_from_text

namespace propopt {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using io_test::message_of;

const fs::path kSource = PROPOPT_SOURCE_DIR;

// The table's path of a key of a case file: list entries as "[]", laminate variables and CONMIN
// controls by their placeholders.
std::string table_path(const std::string& parent, const std::string& name, bool in_list) {
  if (parent == "laminate.values") return parent + ".<variable>";
  if (parent == "optimization.conmin") return parent + ".<NAME>";
  return (parent.empty() ? "" : parent + (in_list ? "[]." : ".")) + name;
}

// Every key path of a case's JSON, as the table names it.
void collect_keys(const json& object, const std::string& parent, bool in_list, std::vector<std::string>& out) {
  for (const auto& [name, value] : object.items()) {
    const std::string path = table_path(parent, name, in_list);
    out.push_back(path);
    if (path == "notes" || path.ends_with(".notes")) continue;
    if (value.is_object()) collect_keys(value, path, false, out);
    if (value.is_array())
      for (const auto& entry : value)
        if (entry.is_object()) collect_keys(entry, path, true, out);
  }
}

TEST(CaseKeyTable, EveryKeyOfTheShippedCasesIsInTheTable) {
  int cases = 0;
  for (const auto& entry : fs::directory_iterator(kSource / "reference/cases")) {
    if (entry.path().extension() != ".json") continue;
    ++cases;
    const json j = read_json_file(entry.path());
    const unsigned format = j.contains("material") ? kCoupledCase : kBemCase;
    std::vector<std::string> keys;
    collect_keys(j, "", false, keys);
    for (const auto& key : keys) {
      SCOPED_TRACE(entry.path().filename().string() + ": " + key);
      ASSERT_NO_THROW((void)case_key(key));
      EXPECT_TRUE(case_key(key).formats & format);
    }
    // ... and the reader takes the file.
    if (format == kCoupledCase) EXPECT_NO_THROW((void)load_case(entry.path())) << entry.path();
    else EXPECT_NO_THROW((void)read_bem_case(entry.path())) << entry.path();
  }
  EXPECT_EQ(cases, 3);  // default.json and the two proxies of propeller 4102
}

// The default case as JSON whose data paths read from anywhere.
json default_json() { return with_absolute_paths(read_json_file(default_case_path()), default_case_path().parent_path()); }

std::string read_error(const json& j) {
  return message_of([&] { (void)case_from_json(j, default_case_path().parent_path(), true); });
}

TEST(CaseKeyTable, AKeyNotInTheTableIsRefusedNamingTheAllowedOnes) {
  json j = default_json();
  j["structure"]["chord_elemnts"] = 4;
  EXPECT_EQ(read_error(j),
            "structure.chord_elemnts is not a known key (allowed: chord_elements, chordwise_thickness, edge_thickness_fraction, "
            "notes, pitch_axis_over_c, ply_thickness_fractions, shear_correction, shear_integration, solver, thickness_scale, "
            "twist_measure)");
  j = default_json();
  j["geometry"] = json::object();
  EXPECT_EQ(read_error(j).rfind("geometry is not a known key (allowed: aeroelastic, airfoil, analysis, description, laminate, "
                                "material, metal, notes, operating, optimization, propeller, structure)",
                                0),
            0u)
      << read_error(j);
  // The bem case takes only its four blocks and the description.
  json bem = default_json();
  for (const char* block : {"material", "metal", "laminate", "structure", "aeroelastic"}) bem.erase(block);
  bem["notes"] = "x";
  EXPECT_EQ(message_of([&] { (void)bem_case_from_json(bem, default_case_path()); }),
            "notes is not a known key (allowed: airfoil, analysis, description, operating, propeller)");
}

TEST(CaseKeyTable, EveryKeyTheReadersNameIsInTheTableOnce) {
  std::map<std::string_view, int> seen;
  for (const CaseKey& k : case_keys()) {
    EXPECT_EQ(++seen[k.key], 1) << k.key << " twice";
    EXPECT_FALSE(k.meaning.empty()) << k.key;
    EXPECT_FALSE(k.fallback.empty()) << k.key;
    if (!k.parent().empty()) {
      const std::string_view block = k.parent().ends_with("[]") ? k.parent().substr(0, k.parent().size() - 2) : k.parent();
      EXPECT_NO_THROW((void)case_key(block)) << "the block of " << k.key;
    }
    if (k.type == KeyType::word) {
      EXPECT_FALSE(k.words.empty()) << k.key;
    }
  }
  for (const auto& key : editable_keys()) EXPECT_NO_THROW((void)case_key(key)) << "the editable key " << key;
  EXPECT_THROW((void)case_key("operating.rpn"), std::logic_error);
}

// A case of the linear section and a station list (the keys the default case, with its table and
// its stations file, does not hold), all stations at one blade angle so that any beta75 rotates them
// within (-90, 90).
json linear_json() {
  json j = default_json();
  j["propeller"].erase("stations_csv");
  j["propeller"].erase("beta_column");
  j["propeller"].erase("beta75_deg");
  j["propeller"]["stations"] = json::array();
  for (const double r : {0.2, 0.6, 1.0}) j["propeller"]["stations"].push_back({{"r_over_R", r}, {"chord_over_D", 0.06}, {"beta_deg", 20.0}, {"t_over_c", 0.12}});
  j["airfoil"] = {{"model", "linear"}, {"cl_alpha_per_rad", 5.65}, {"alpha0_deg", -5.0}, {"cl_max", 1.2}, {"cl_min", -1.2},
                  {"cd0", 0.008}, {"cl_at_cd0", 0.3}, {"cd2", 0.01}};
  return j;
}

// One entry of each constraint type, its required keys given.
json constraint_of(std::string_view type) {
  json c = {{"type", std::string(type)}};
  if (type == "tip_deflection") c["max_m"] = 0.1;
  if (type == "thrust") c["min_CT"] = 0.05;
  return c;
}

// The value as the file would hold it: a count as a JSON integer.
json value_json(const CaseKey& k, double v) { return k.has_count ? json(static_cast<long long>(v)) : json(v); }

struct Probe {
  std::string what;                       // the key path as the file has it ("propeller.stations[2].r_over_R")
  std::function<std::string(double)> read;  // the reader's message with the key set to v, "(accepted)" if it reads
};

// Sets the key of `k` to v in the right base case and reads it; the station keys at `station`.
Probe probe_of(const CaseKey& k, int station) {
  std::string key(k.key);
  const auto set_at = [&k](json& j, const std::string& dotted, double v) { j[case_key_pointer(dotted)] = value_json(k, v); };
  if (key.starts_with("optimization.constraints[].")) {
    const std::string type(bar_list(k.variant).front());
    const std::string name(k.name());
    return {"optimization.constraints[0]." + name, [&k, type, name](double v) {
              json c = constraint_of(type);
              c[name] = value_json(k, v);
              return message_of([&] { (void)read_optimization_settings(json{{"constraints", json::array({c})}}); });
            }};
  }
  if (key.starts_with("optimization.")) {
    const std::string name(k.name());
    return {key, [&k, name](double v) {
              return message_of([&] { (void)read_optimization_settings(json{{name, value_json(k, v)}}); });
            }};
  }
  if (key == "laminate.values.<variable>") key = "laminate.values.theta";
  const bool linear = k.variant == "linear" || key.starts_with("propeller.");
  if (key.starts_with("propeller.stations[]")) key.replace(key.find("[]"), 2, "." + std::to_string(station));
  std::string what = key;
  if (const auto at = what.find(".stations." + std::to_string(station)); at != std::string::npos)
    what.replace(at, 10 + std::to_string(station).size(), ".stations[" + std::to_string(station) + "]");
  return {what, [key, linear, set_at](double v) {
            json j = linear ? linear_json() : default_json();
            j["material"]["strengths"] = {{"Xt", 1.5e9}, {"Xc", 1.2e9}, {"Yt", 5e7}, {"Yc", 2e8}, {"S12", 7e7}};
            set_at(j, key, v);
            return read_error(j);
          }};
}

// The name of the probed key as the file has it ("theta" of "laminate.values.theta").
std::string name_of(const Probe& p) { return p.what.substr(p.what.rfind('.') + 1); }

// A refusal of the key: the message names it and says what is allowed ("must be").
bool refuses(const CaseKey& k, const Probe& p, const std::string& message) {
  return message.find(name_of(p)) != std::string::npos && message.find("must be") != std::string::npos &&
         (k.checked_by != CheckedBy::table || message.find(k.wording == RangeWording::dots ? std::to_string(k.count.hi)
                                                                                        : k.allowed_text()) != std::string::npos);
}
// An acceptance: nothing refuses the key itself (another key's rule may still speak).
// The key is refused when the message starts with its path, or when a library's message, passed on
// after the block's name ("airfoil: FILE: cd90 must be ..."), names it.
bool accepts(const CaseKey&, const Probe& p, const std::string& message) {
  const bool named_first = message.rfind(p.what + " must be", 0) == 0 || message.rfind(p.what + " (", 0) == 0;
  return !named_first && message.find(": " + name_of(p) + " must be") == std::string::npos;
}

TEST(CaseKeyTable, EveryRangeOfTheTableIsTheOneTheReaderApplies) {
  int probed = 0;
  for (const CaseKey& k : case_keys()) {
    if (!k.has_range && !k.has_count) continue;
    SCOPED_TRACE(std::string(k.key));
    ++probed;
    if (k.has_count) {
      const Probe lo = probe_of(k, 0), hi = probe_of(k, 2);
      EXPECT_TRUE(refuses(k, lo, lo.read(k.count.lo - 1))) << lo.read(k.count.lo - 1);
      EXPECT_TRUE(refuses(k, hi, hi.read(k.count.hi + 1))) << hi.read(k.count.hi + 1);
      EXPECT_TRUE(accepts(k, lo, lo.read(k.count.lo))) << lo.read(k.count.lo);
      EXPECT_TRUE(accepts(k, hi, hi.read(k.count.hi))) << hi.read(k.count.hi);
      continue;
    }
    // Each end: just beyond it refused (at it, for an open end), at it (just within, for an open end) taken.
    const InputRange& r = k.range;
    const auto step = [](double bound) { return 1e-6 * std::max(1.0, std::abs(bound)); };
    const Probe lo = probe_of(k, 0), hi = probe_of(k, 2);
    const double below = r.lo_open ? r.lo : r.lo - step(r.lo), above = r.hi_open ? r.hi : r.hi + step(r.hi);
    const double low_in = r.lo_open ? r.lo + step(r.lo) : r.lo, high_in = r.hi_open ? r.hi - step(r.hi) : r.hi;
    EXPECT_TRUE(refuses(k, lo, lo.read(below))) << below << ": " << lo.read(below);
    EXPECT_TRUE(accepts(k, lo, lo.read(low_in))) << low_in << ": " << lo.read(low_in);
    if (!std::isfinite(r.hi)) continue;  // no upper end ("> 0")
    EXPECT_TRUE(refuses(k, hi, hi.read(above))) << above << ": " << hi.read(above);
    EXPECT_TRUE(accepts(k, hi, hi.read(high_in))) << high_in << ": " << hi.read(high_in);
  }
  EXPECT_GT(probed, 50);
}

TEST(CaseKeyTable, EveryWordOfTheTableIsTheOneTheReaderTakes) {
  for (const CaseKey& k : case_keys()) {
    if (k.type != KeyType::word) continue;
    SCOPED_TRACE(std::string(k.key));
    const auto read_with = [&](const std::string& word) {
      const std::string name(k.name());
      if (k.key == "optimization.constraints[].type")
        return message_of([&] {
          json c = constraint_of(word);
          (void)read_optimization_settings(json{{"constraints", json::array({c})}});
        });
      if (k.key.starts_with("optimization."))
        return message_of([&] { (void)read_optimization_settings(json{{name, word}}); });
      json j = k.variant == "linear" || word == "linear" ? linear_json() : default_json();
      j[case_key_pointer(std::string(k.key))] = word;
      return read_error(j);
    };
    for (const std::string_view word : bar_list(k.words)) EXPECT_EQ(read_with(std::string(word)), "(accepted)") << word;
    const std::string refused = read_with("no_such_word");
    EXPECT_NE(refused.find(std::string(k.name())), std::string::npos) << refused;
    EXPECT_TRUE(refused.find("must be") != std::string::npos || refused.find("allowed") != std::string::npos) << refused;
  }
}

// The typed default of every key whose default the table gives as a number, as the page shows it.
TEST(CaseKeyTable, EveryDefaultOfTheTableIsTheReadersDefault) {
  json j = default_json();
  for (const char* optional : {"analysis", "metal", "laminate", "structure", "aeroelastic"}) j.erase(optional);
  for (const char* key : {"rho", "kinematic_viscosity"}) j["operating"].erase(key);
  j["propeller"].erase("chord_scale");
  j["airfoil"].erase("beyond_table");
  const Case c = case_from_json(j, default_case_path().parent_path());
  const OptimizationSettings o;
  const DesignConstraint dc;
  const bem::TableSettings table;
  const bem::LinearSection::Parameters linear;
  const std::map<std::string, double> typed = {
      {"propeller.chord_scale", c.propeller.chord_scale},
      {"propeller.datum_offset_deg", c.propeller.datum_offset_deg},
      {"airfoil.cm", linear.cm},
      {"airfoil.blend_deg", table.blend_deg},
      {"airfoil.cd90", table.cd90},
      {"airfoil.cd_polar_k", c.cd_polar_k},
      {"airfoil.cd_polar_cl0", c.cd_polar_cl0},
      {"operating.rho", c.operating.rho},
      {"operating.kinematic_viscosity", c.operating.kinematic_viscosity},
      {"analysis.elements", c.analysis.elements},
      {"material.density", c.material_density},
      {"metal.E", c.metal.E},
      {"metal.nu", c.metal.nu},
      {"metal.density", c.metal.density},
      {"laminate.values.<variable>", c.laminate_values.at(0)},
      {"structure.edge_thickness_fraction", c.structure.edge_thickness_fraction},
      {"structure.thickness_scale", c.structure.thickness_scale},
      {"structure.pitch_axis_over_c", c.structure.pitch_axis_over_c},
      {"structure.chord_elements", c.structure.chord_elements},
      {"structure.shear_correction", c.structure.plate.shear_correction},
      {"aeroelastic.tolerance_deg", c.aeroelastic.tolerance_deg},
      {"aeroelastic.max_passes", c.aeroelastic.max_passes},
      {"aeroelastic.relaxation", c.aeroelastic.relaxation},
      {"aeroelastic.divergence_twist_deg", c.aeroelastic.divergence_twist_deg},
      {"optimization.start_deg", o.start_every_deg},
      {"optimization.objective_scale", o.formulation.objective_scale},
      {"optimization.report_iprint", o.report_iprint},
      {"optimization.fd_threads", o.fd_threads},
      {"optimization.constraints[].safety_factor", dc.safety_factor},
      {"optimization.constraints[].margin", dc.margin},
      {"optimization.constraints[].per_rev", dc.per_rev},
  };
  const std::map<std::string, std::string> named = {
      {"propeller.beta_column", "beta_deg"},  // the reader's literal; the shipped cases name beta_15_deg
      {"airfoil.beyond_table", table.beyond == bem::BeyondTable::clip ? "clip" : "flat_plate"},
      {"analysis.inflow", bem::to_string(c.analysis.inflow)},
      {"analysis.tip_loss", c.analysis.tip_loss ? "true" : "false"},
      {"analysis.hub_loss", c.analysis.hub_loss ? "true" : "false"},
      {"metal.name", c.metal.name},
      {"laminate.stack", c.laminate_stack},
      {"laminate.order", to_string(c.ply_order)},
      {"structure.chordwise_thickness", to_string(c.structure.chordwise_thickness)},
      {"structure.twist_measure", c.structure.twist_measure == TwistMeasure::chord_slope ? "chord_slope" : "mean_rotation"},
      {"structure.shear_integration", c.structure.plate.shear_integration == fem::PlateSettings::ShearIntegration::selective ? "selective" : "full"},
      {"structure.solver", c.structure.plate.solver == fem::PlateSettings::Solver::banded_lapack ? "banded_lapack" : "other"},
      {"aeroelastic.aitken", c.aeroelastic.aitken ? "true" : "false"},
      {"aeroelastic.centrifugal_stiffening", c.aeroelastic.centrifugal_stiffening ? "true" : "false"},
      {"optimization.angle_unit", std::string(angle_unit_name(o.formulation.angle_unit))},
  };
  for (const CaseKey& k : case_keys()) {
    SCOPED_TRACE(std::string(k.key));
    const std::string fallback(k.fallback);
    if (const auto it = typed.find(std::string(k.key)); it != typed.end()) {
      EXPECT_EQ(number_text(it->second), fallback);
    } else if (const auto word = named.find(std::string(k.key)); word != named.end()) {
      EXPECT_EQ(word->second, fallback);
    } else {
      // Every other default is no value: required, absent, or a rule in words.
      EXPECT_FALSE(number_from_text(fallback).has_value()) << "a numeric default the test does not compare: " << fallback;
      EXPECT_TRUE(k.type != KeyType::boolean) << "a switch whose default the test does not compare";
    }
  }
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CaseKeyTable, DocsPageIsWrittenFromTheTable) {
  const fs::path page = kSource / "docs/case-format.md";
  const std::string expected = case_keys_markdown();
  if (const char* write = std::getenv("PROPOPT_WRITE_CASE_FORMAT"); write && std::string(write) == "1")
    std::ofstream(page) << expected;
  EXPECT_EQ(read_text(page), expected) << "docs/case-format.md differs from the table of case keys: write it again with "
                                          "PROPOPT_WRITE_CASE_FORMAT=1 build/tests/io/io_tests --gtest_filter='CaseKeyTable.*'";
}

}  // namespace
}  // namespace propopt
