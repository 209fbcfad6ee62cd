// A case file with its overrides (case_overrides.hpp).
#include "propopt/case_formats/case_overrides.hpp"

#include "propopt/base/errors.hpp"
#include "propopt/case_formats/case_file.hpp"
#include "propopt/common/printable.hpp"
#include "propopt/coupling/case_settings.hpp"

namespace propopt {

std::vector<CaseSetting> CaseOverrides::settings() const {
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

void CaseOverrides::apply_to(Case& c) const {
  const auto overrides = settings();
  try {
    for (const auto& o : overrides) apply_setting(c, o);
  } catch (const InputError& e) {
    throw InputError(override_origin + ": " + e.what());
  }
}

CaseSource CaseOverrides::source() const {
  CaseSource s;
  if (!case_file.empty()) s.file = case_file;
  s.overrides = settings();
  s.allow_large = allow_large;
  return s;
}

Case CaseOverrides::load() const {
  Case c = load_case(case_file.empty() ? default_case_path() : std::filesystem::path(case_file), allow_large);
  apply_to(c);
  return c;
}

}  // namespace propopt
