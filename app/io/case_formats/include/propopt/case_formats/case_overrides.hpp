// A case file and the typed overrides of its laminate, rotational speed and chord scale, as the
// command line (CaseOptions, propopt/cli/case_options.hpp) and the Python package (load_case) give
// them; --allow-large; and the translation of a diverging loop (a property of the case: beyond its
// divergence speed) into bad input.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/coupling/case.hpp"
#include "propopt/coupling/case_settings.hpp"

namespace propopt {

// Where a study's case comes from (`reproduce`, `study sensitivity`, `study search`): the file, the
// typed overrides applied to it after reading, and whether it may exceed the memory budget.
struct CaseSource {
  std::optional<std::filesystem::path> file;  // default reference/cases/default.json
  std::vector<CaseSetting> overrides;         // --rpm, --chord-scale, --laminate: typed edits of the case
  bool allow_large = false;  // --allow-large: the case's blade mesh and N1..N5 beyond the memory budget
};

struct CaseOverrides {
  std::string case_file;             // empty: reference/cases/default.json
  std::optional<std::string> laminate;
  std::optional<double> rpm;
  std::optional<double> chord_scale;
  // --allow-large: a blade mesh (analysis.elements x structure.chord_elements) or optimization.conmin
  // N1..N5 beyond the memory budget run anyway (input_limits.hpp); sweep: also beyond 10^6 points.
  bool allow_large = false;
  // How a message names the overrides' source (the Python package: its load_case arguments).
  std::string override_origin = "command-line override";

  // Loads the case and applies the overrides (InputError naming the option on bad values).
  Case load() const;
  // The overrides as typed edits of the case (case_settings.hpp); InputError for a malformed stack.
  std::vector<CaseSetting> settings() const;
  // Applies them to a loaded case, re-validated (errors prefixed "command-line override: ").
  void apply_to(Case& c) const;
  // The file, the overrides and allow_large as a study reads them (InputError for a malformed stack).
  CaseSource source() const;
};

// Runs f; a DivergenceError becomes an InputError (exit 2) with the same message.
template <class F>
auto divergence_is_bad_input(F&& f) {
  try {
    return f();
  } catch (const DivergenceError& e) {
    throw InputError(e.what());
  }
}

}  // namespace propopt
