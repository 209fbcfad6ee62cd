// Hypothesis variants of the reproduction: each is ONE model hypothesis (a named setting of the
// case, reference/ASSUMPTIONS.md "Model hypotheses") plus its calibration, and each calibration
// states the published numbers it reads. A variant is scored only on the Table 1-3 numbers its fit
// targets do not determine (variant_score.hpp), so a fit can never be scored on what it was fitted to.
#pragma once

#include <string>
#include <vector>

#include "propopt/case_formats/comparison_paper.hpp"
#include "propopt/coupling/case_settings.hpp"
#include "propopt/studies/paper/calibration.hpp"

namespace propopt {

// What a calibration may be fitted to.
enum class FitTargets {
  none,
  // The metal blade's C_T and C_P at the paper's two reference states (Tables 2 and 3 "initial").
  metal_values,
  // metal_values, then the flexibility setting alone to Fig. 5's composite C_T band (min and max
  // over theta at J = 0.45, 0.5, 0.55): the only published numbers that measure how much the blade
  // twists without being an optimization result.
  metal_values_then_figure5_band,
  // metal_values plus Fig. 5's metallic C_T at the J not already a reference state (0.45, 0.55;
  // calibration.hpp paper_figure5_metal_targets): the metal blade's thrust against J.
  metal_values_and_figure5_metal,
};
const char* to_string(FitTargets targets);

// A setting of the hypothesis, set in the case before the calibration ("laminate.order",
// "propeller.datum_offset_deg", ...: a typed edit, case_settings.hpp).
using HypothesisSetting = CaseSetting;

struct VariantDefinition {
  std::string name;                        // "proxy", "calibrated", ...
  std::string hypothesis;                  // in words, for variants.csv and the report
  std::vector<HypothesisSetting> settings;  // the hypothesis as case settings (empty: the case as given)
  std::vector<std::string> fitted;         // calibration parameters (calibration.hpp names) fitted to metal values
  std::string flexibility_parameter;       // fitted to the Fig. 5 band (metal_values_then_figure5_band only)
  FitTargets targets = FitTargets::none;
};

// The shipped variants, in report order; `proxy` and `calibrated` first (their names and numbers
// are those of the reproduction before variants existed).
const std::vector<VariantDefinition>& variant_catalogue();
const VariantDefinition& variant_named(const std::string& name);  // throws InputError listing the names
std::string variant_names();                                        // "proxy, calibrated, ..."
std::vector<std::string> variant_catalogue_names();                 // every name, in catalogue order

// A published number, named as comparison.csv names it: table "1".."3" or "fig5", objective
// ("max C_T", "metallic C_T", "composite C_T range min", ...), quantity ("initial", "CT_J0.45", ...).
struct PublishedNumber {
  std::string table, objective, quantity;
  double value = 0.0;
  bool operator==(const PublishedNumber&) const = default;
};

// Every published number the variant's calibration reads, with its value. Pure: depends only on the
// definition and `paper` (the test changes scored numbers and checks this list and the fit stay).
std::vector<PublishedNumber> fit_target_numbers(const VariantDefinition& v, const PaperTables& paper);

// The Table 1-3 numbers that the fit targets determine and so cannot be scored: the metal
// ("initial") C_T, C_P and eta = J C_T / C_P of every table row at a state whose metal C_T and C_P
// were fitted (Table 1 runs at Table 3's state, table1_beta75_deg).
struct DeterminedNumber {
  std::string table, objective, quantity;
};
std::vector<DeterminedNumber> determined_numbers(const VariantDefinition& v, const PaperTables& paper,
                                                 double table1_beta75_deg);

// The metal states the variant's metal calibration fits (empty for FitTargets::none): what
// prepare_variant (reproduce.hpp) passes to calibrate(). Reads only fit_target_numbers' numbers.
std::vector<CalibrationTarget> variant_calibration_targets(const VariantDefinition& v, const PaperTables& paper);

// "key=value;key=value" of the hypothesis settings plus the fitted parameter names, for variants.csv.
std::string settings_text(const VariantDefinition& v);
std::string fit_targets_text(const VariantDefinition& v, const PaperTables& paper);

}  // namespace propopt
