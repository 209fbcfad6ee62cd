// The CLI11 options of a case (case_options.hpp).
#include "propopt/cli/case_options.hpp"

#include "propopt/base/input_ranges.hpp"

namespace propopt {

void CaseOptions::add_to(CLI::App& cmd, const std::string& laminate_help, const std::string& allow_large_help) {
  cmd.add_option("case", case_file, "case file (JSON); default: reference/cases/default.json");
  if (!laminate_help.empty()) cmd.add_option("--laminate", laminate, laminate_help);
  cmd.add_option("--rpm", rpm, "rotational speed in " + ranges::rpm.text() +
                                   " (overrides operating.rpm); the loads scale with rpm^2");
  cmd.add_option("--chord-scale", chord_scale, "chord scale of the propeller in " + ranges::chord_scale.text() +
                                                   " (overrides propeller.chord_scale)");
  cmd.add_flag("--allow-large", allow_large,
               allow_large_help.empty() ? std::string("run a case whose blade mesh or optimization.conmin N1..N5 need more "
                                                      "than the memory limit (docs/cli.md: Limits)")
                                        : allow_large_help);
}

}  // namespace propopt
