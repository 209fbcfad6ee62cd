// The CSV splitter (csv.hpp).
#include "propopt/formats/csv.hpp"

#include <stdexcept>

namespace propopt {
namespace {

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

}  // namespace

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  std::vector<bool> quoted_field(1, false);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        fields.back() += ch;
      }
    } else if (ch == '"') {
      quoted = true;
      quoted_field.back() = true;
    } else if (ch == ',') {
      fields.emplace_back();
      quoted_field.push_back(false);
    } else if (ch != '\r') {
      fields.back() += ch;
    }
  }
  for (std::size_t k = 0; k < fields.size(); ++k)
    if (!quoted_field[k]) fields[k] = trimmed(fields[k]);
  return fields;
}

std::optional<double> number_from_text(const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (text.empty() || used != text.size()) return std::nullopt;
  return v;
}

}  // namespace propopt
