// Command-line options shared by every subcommand that takes a coupled-analysis case (`analyze`,
// `sweep`, `optimize`): the optional case file and the typed overrides of its laminate, rotational
// speed and chord scale, and the translation of a diverging loop (a property of the case: beyond
// its divergence speed) into bad input.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "aeroelastic.hpp"
#include "case.hpp"
#include "case_settings.hpp"

namespace propopt {

struct CaseOptions {
  std::string case_file;             // empty: reference/cases/default.json
  std::optional<std::string> laminate;
  std::optional<double> rpm;
  std::optional<double> chord_scale;

  // `laminate_help` describes --laminate for the subcommand; empty: no --laminate (reproduce and study,
  // whose tables name their own stacks).
  void add_to(CLI::App& cmd, const std::string& laminate_help = "stacking sequence, e.g. \"[0/90/30]s\" or \"[0/90/theta]s\"");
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
