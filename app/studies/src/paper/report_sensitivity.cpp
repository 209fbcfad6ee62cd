#include "propopt/studies/paper/report_sensitivity.hpp"
#include "propopt/common/output_text.hpp"

#include <cstdio>
#include <sstream>
#include <vector>

namespace propopt {
namespace {

const std::vector<std::string>& tables() {
  static const std::vector<std::string> t{"1", "2", "3"};
  return t;
}
const std::vector<std::string>& objectives() {
  static const std::vector<std::string> o{"max C_T", "min C_P", "max eta"};
  return o;
}

// The settings in the order of their first row, each with its values as the CSV writes them.
std::vector<std::pair<std::string, std::string>> settings_and_values(const std::vector<SensitivityRow>& rows) {
  std::vector<std::pair<std::string, std::string>> out;
  std::vector<std::string> seen_values;
  for (const auto& r : rows) {
    if (r.setting == "baseline") continue;
    if (out.empty() || out.back().first != r.setting) {
      out.push_back({r.setting, ""});
      seen_values.clear();
    }
    bool seen = false;
    for (const auto& v : seen_values) seen |= v == r.value;
    if (seen) continue;
    seen_values.push_back(r.value);
    out.back().second += (out.back().second.empty() ? "" : ", ") + r.value;
  }
  return out;
}

std::string baseline_cell(const std::vector<SensitivityRow>& rows, const std::string& table, const std::string& objective,
                          const std::string& quantity, propopt_common::NumberFormat format) {
  for (const auto& r : rows)
    if (r.setting == "baseline" && r.table == table && r.objective == objective && r.quantity == quantity) {
      return propopt_common::formatted(r.computed, format);
    }
  return "n/a";
}

void header(std::ostringstream& md) {
  md << "| setting | values |";
  for (const auto& t : tables())
    for (const auto& o : objectives()) md << " T" << t << " " << o << " |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < tables().size() * objectives().size(); ++i) md << "---|";
  md << "\n";
}

// One table: the baseline row, then one row per setting; `quantities` per cell (theta1, theta2).
void swing_table(std::ostringstream& md, const std::vector<SensitivityRow>& rows,
                 const std::vector<std::string>& quantities, propopt_common::NumberFormat format) {
  header(md);
  auto cells = [&](const auto& cell) {
    for (const auto& t : tables())
      for (const auto& o : objectives()) {
        std::string c;
        for (const auto& q : quantities) {
          if (t == "1" && q == "theta2_deg") continue;  // one variable in Table 1
          c += (c.empty() ? "" : " / ") + cell(t, o, q);
        }
        md << " " << c << " |";
      }
    md << "\n";
  };
  md << "| baseline | |";
  cells([&](const std::string& t, const std::string& o, const std::string& q) { return baseline_cell(rows, t, o, q, format); });
  for (const auto& [setting, values] : settings_and_values(rows)) {
    md << "| `" << setting << "` | " << values << " |";
    // A named reference, not the binding itself: clang before 16 cannot capture a structured
    // binding in a lambda (C++20 allows it; GCC does).
    const std::string& setting_key = setting;
    cells([&](const std::string& t, const std::string& o, const std::string& q) {
      return swing_cell(rows, setting_key, t, o, q, format);
    });
  }
  md << "\n";
}

}  // namespace

std::string swing_cell(const std::vector<SensitivityRow>& rows, const std::string& setting, const std::string& table,
                       const std::string& objective, const std::string& quantity, propopt_common::NumberFormat format) {
  for (const SwingBar& b : swing_bars(rows, table, objective, quantity))
    if (b.setting == setting) {
      const std::string lo = propopt_common::formatted(b.low, format);
      return b.low == b.high ? lo : lo + " .. " + propopt_common::formatted(b.high, format);  // one value tried: its change
    }
  return "n/a";
}

std::string sensitivity_section(const std::optional<SensitivityResult>& study, const std::string& variant) {
  propopt_common::OutputText md;
  md << "## Sensitivity\n\n";
  if (!study) {
    md << "Not run: `propopt reproduce --sensitivity[=VARIANT]` (default `calibrated`) adds each unknown's effect on "
          "every published quantity here, with `sensitivity.csv` and `tornado_*.png`.\n\n";
    return md.str();
  }
  md << "`propopt study sensitivity` around variant `" << variant << "` (" << study->rows.size()
     << " quantities, `sensitivity.csv`, `tornado_*.png`): each setting of `reference/ASSUMPTIONS.md` varied alone "
        "over the values listed, CONMIN from its default start (no grid). Each cell is the change from the baseline "
        "(first row), smallest .. largest over the setting's values (one number: one value tried).\n\n";
  md << "% change of each optimization (percentage points):\n\n";
  swing_table(md, study->rows, {"pct_change"}, propopt_common::signed_significant(3));
  md << "Optimum angles (deg; Tables 2 and 3: theta1 / theta2):\n\n";
  swing_table(md, study->rows, {"theta1_deg", "theta2_deg"}, propopt_common::signed_significant(3));
  if (!study->failures.empty()) {
    md << "Not computed:\n\n";
    for (const auto& f : study->failures) md << "- " << f << "\n";
    md << "\n";
  }
  return md.str();
}

}  // namespace propopt
