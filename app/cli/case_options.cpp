// Shared case options of analyze, sweep and optimize (case_options.hpp).
#include "case_options.hpp"

#include "case_file.hpp"
#include "case_settings.hpp"
#include "errors.hpp"
#include "input_ranges.hpp"
#include "propopt_common/printable.hpp"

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

std::vector<CaseSetting> CaseOptions::settings() const {
  std::vector<CaseSetting> out;
  if (laminate) {
    if (propopt_common::has_control_character(*laminate))
      throw InputError("--laminate contains a control character (a newline, tab or escape): \"" + *laminate + "\"");
    parse_laminate(*laminate);  // InputError naming the notation problem
    out.push_back({"laminate.stack", *laminate});
  }
  if (rpm) out.push_back({"operating.rpm", *rpm});
  if (chord_scale) out.push_back({"propeller.chord_scale", *chord_scale});
  return out;
}

void CaseOptions::apply_to(Case& c) const {
  const auto overrides = settings();
  try {
    for (const auto& o : overrides) apply_setting(c, o);
  } catch (const InputError& e) {
    throw InputError(override_origin + ": " + e.what());
  }
}

Case CaseOptions::load() const {
  Case c = load_case(case_file.empty() ? default_case_path() : std::filesystem::path(case_file), allow_large);
  apply_to(c);
  return c;
}

}  // namespace propopt
