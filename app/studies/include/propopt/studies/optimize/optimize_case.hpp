// The case file of `propopt optimize` / `propopt reproduce`: the typed coupled-analysis case
// (case.hpp) plus the typed "optimization" block (optimize_settings.hpp), and the case file as
// read, which records every typed edit so that a study can write the case it ran (case.json).
#pragma once

#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "propopt/case_formats/case_overrides.hpp"
#include "propopt/case_formats/optimize_settings.hpp"
#include "propopt/coupling/case.hpp"
#include "propopt/coupling/case_settings.hpp"

namespace propopt {

struct OptimizationCase {
  // The case file as read, with the settings of apply_setting written in: only for writing the
  // case out (written_case_json); the analysis reads analysis_case.
  nlohmann::json json;
  std::filesystem::path dir;      // relative paths in the case are relative to this folder
  std::filesystem::path file;
  Case analysis_case;
  OptimizationSettings settings;
};

// The given case file, or reference/cases/default.json. Throws InputError naming the file and key.
// allow_large (`--allow-large`): the blade mesh and N1..N5 may exceed limits::kMaxWorkBytes.
OptimizationCase load_optimization_case(const std::optional<std::filesystem::path>& file, bool allow_large = false);

// A typed edit of the analysis case (re-validated; errors prefixed with the file name), recorded in
// the case's JSON.
void apply_setting(OptimizationCase& oc, const CaseSetting& setting);
OptimizationCase with_setting(const OptimizationCase& oc, const CaseSetting& setting);
// The command line's overrides (--laminate, --rpm, --chord-scale), errors prefixed
// "command-line override: ".
void apply_overrides(OptimizationCase& oc, const std::vector<CaseSetting>& overrides);
// A study's case: the source's file read (load_optimization_case), then its overrides applied.
OptimizationCase load_optimization_case(const CaseSource& source);

// The case file that reruns this case from any folder: its JSON with the data file paths
// (propeller.stations_csv, airfoil.table) made absolute.
nlohmann::json written_case_json(const OptimizationCase& oc);

}  // namespace propopt
