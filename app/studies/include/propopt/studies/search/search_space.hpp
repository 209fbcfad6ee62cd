// The space of `propopt study search` (SPACE.json): the hypotheses searched, each a case setting with
// its levels, run as their full product; the calibration stages every combination runs before it is
// scored; the tables. Combination k is numbered in row-major order of the settings as written (the
// last setting varies fastest), so a combination's number names the same settings on every machine.
//
//   { "settings": { "laminate.order": ["outer_first", "midplane_first"], "operating.rpm": [800, 1000] },
//     "fit": [ { "settings": ["propeller.chord_scale", "airfoil.cd_scale"], "targets": "metal" },
//              { "settings": ["structure.thickness_scale"], "targets": "figure5_band" } ],
//     "tables": [1, 2, 3] }
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "propopt/coupling/case_settings.hpp"
#include "propopt/studies/optimize/optimize_case.hpp"
#include "propopt/studies/paper/calibration.hpp"

namespace propopt {

// One searched setting and its levels, in the order written.
struct SearchAxis {
  std::string key;
  std::vector<SettingValue> levels;
};

// What a fit stage is fitted to (calibration.hpp, figure5_band.hpp):
//   metal          the metal blade's C_T and C_P at Tables 2 and 3's states (their "initial" values);
//   figure5_metal  the same plus Fig. 5's metallic C_T at J = 0.45 and 0.55;
//   figure5_band   Fig. 5's composite C_T band (one setting: the blade's flexibility).
enum class SearchTarget { metal, figure5_metal, figure5_band };
const char* to_string(SearchTarget t);

struct FitStage {
  std::vector<CalibrationParameter> parameters;  // case keys and the calibration's bounds
  SearchTarget target = SearchTarget::metal;
};

struct SearchSpace {
  std::vector<SearchAxis> axes;   // in the order written
  std::vector<FitStage> fit;      // in order
  std::vector<std::string> tables{"1", "2", "3"};
  std::size_t size() const;       // the product of the level counts
  // The settings of combination k (0-based): row-major over the axes, the last fastest.
  std::vector<CaseSetting> combination(std::size_t k) const;
};

// The largest product the search accepts (beyond it a space is a typo, not a study).
inline constexpr std::size_t kMaxCombinations = 1000000;

// Parses SPACE.json's text and checks it against `base`: every level is applied to the case (the
// case's own validation names the allowed range), a fit setting must be a calibration parameter and
// not also searched. InputError "SPACE.json: <field>: <why>" (exit 2) for unknown keys, wrong types,
// out-of-range values, an empty product, more than kMaxCombinations, a fit setting also searched.
SearchSpace parse_search_space(const std::string& json_text, const OptimizationCase& base);

// A searched setting: an optimization key ("optimization.conmin.DELFUN", "optimization.start_deg",
// "optimization.angle_unit", "optimization.objective_scale": optimize_settings_edit.hpp) sets
// the CONMIN controls, start or formulation of every optimization; any other key is a case key
// (case_settings.hpp).
void apply_search_setting(OptimizationCase& c, const CaseSetting& setting);

// The combination whose every setting is at the case's own value (with the default space's fits,
// the variant figure5_band): the search's reference. nullopt when some setting has no such level.
std::optional<std::size_t> case_combination(const SearchSpace& space, const OptimizationCase& base);

// "key=value; key=value" of a combination's settings.
std::string combination_text(const std::vector<CaseSetting>& settings);

}  // namespace propopt
