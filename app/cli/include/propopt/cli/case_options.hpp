// Command-line options shared by every subcommand that takes a coupled-analysis case (`analyze`,
// `sweep`, `optimize`, `reproduce`, `study`): the optional case file and the typed overrides of
// propopt/case_formats/case_overrides.hpp, as CLI11 options.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "propopt/case_formats/case_overrides.hpp"

namespace propopt {

inline constexpr const char* kLaminateHelp = "stacking sequence, e.g. \"[0/90/30]s\" or \"[0/90/theta]s\"";

struct CaseOptions : CaseOverrides {
  // `laminate_help` describes --laminate for the subcommand; empty: no --laminate (reproduce and study,
  // whose tables name their own stacks).
  // `allow_large_help` describes --allow-large (empty: the blade mesh and N1..N5).
  void add_to(CLI::App& cmd, const std::string& laminate_help = kLaminateHelp,
              const std::string& allow_large_help = "");
};

}  // namespace propopt
