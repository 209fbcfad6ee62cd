// Command-line options shared by every subcommand that takes a coupled-analysis case (`analyze`,
// `sweep`, `optimize`, `reproduce`, `study`): the optional case file, the typed overrides of its
// laminate, rotational speed and chord scale, --allow-large, and the translation of a diverging loop (a property of the case: beyond
// its divergence speed) into bad input.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "aeroelastic.hpp"
#include "case.hpp"
#include "case_settings.hpp"

namespace propopt {

inline constexpr const char* kLaminateHelp = "stacking sequence, e.g. \"[0/90/30]s\" or \"[0/90/theta]s\"";

struct CaseOptions {
  std::string case_file;             // empty: reference/cases/default.json
  std::optional<std::string> laminate;
  std::optional<double> rpm;
  std::optional<double> chord_scale;
  // --allow-large: a blade mesh (analysis.elements x structure.chord_elements) or optimization.conmin
  // N1..N5 beyond the memory budget run anyway (input_limits.hpp); sweep: also beyond 10^6 points.
  bool allow_large = false;
  // How a message names the overrides' source (the Python package: its load_case arguments).
  std::string override_origin = "command-line override";

  // `laminate_help` describes --laminate for the subcommand; empty: no --laminate (reproduce and study,
  // whose tables name their own stacks).
  // `allow_large_help` describes --allow-large (empty: the blade mesh and N1..N5).
  void add_to(CLI::App& cmd, const std::string& laminate_help = kLaminateHelp,
              const std::string& allow_large_help = "");
  // Loads the case and applies the overrides (InputError naming the option on bad values).
  Case load() const;
  // The overrides as typed edits of the case (case_settings.hpp); InputError for a malformed stack.
  std::vector<CaseSetting> settings() const;
  // Applies them to a loaded case, re-validated (errors prefixed "command-line override: ").
  void apply_to(Case& c) const;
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
