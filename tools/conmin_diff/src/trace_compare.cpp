// Call-trace comparison (reference calls.csv, propopt trace.csv: call,kind,x1..xn,obj,g1..gm,
// infog,iter): rows aligned by position, the call number, kind, infog and iter compared exactly,
// the numbers with the tolerance (they are printed with 17 digits, so no last-digit rule).
#include <cctype>
#include <cstdlib>
#include <string>
#include <vector>

#include "printed_numbers.hpp"

namespace conmin_diff {

namespace {

struct Row {
  int line = 0;
  std::vector<std::string> fields;
};

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields;
  std::string f;
  for (const char ch : line) {
    if (ch == ',') {
      fields.push_back(detail::trim(f));
      f.clear();
    } else {
      f.push_back(ch);
    }
  }
  fields.push_back(detail::trim(f));
  return fields;
}

std::vector<Row> read_rows(std::string_view text) {
  std::vector<Row> rows;
  detail::for_each_nonblank_line(text, [&](int number, const std::string& line) { rows.push_back({number, split_csv(line)}); });
  return rows;
}

/// "x3" -> "X(3)", "obj" -> "OBJ", "g2" -> "G(2)", "df1" -> "DF(1)".
std::string quantity(const std::string& column) {
  std::size_t k = 0;
  while (k < column.size() && !std::isdigit(static_cast<unsigned char>(column[k]))) ++k;
  std::string name;
  for (std::size_t i = 0; i < k; ++i)
    name.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(column[i]))));
  return k < column.size() ? name + "(" + column.substr(k) + ")" : name;
}

bool exact_column(const std::string& column) {
  return column == "call" || column == "kind" || column == "infog" || column == "iter";
}

detail::PrintedNumber parse_field(const std::string& field, const std::string& file, int line,
                                  const std::string& column) {
  char* end = nullptr;
  detail::PrintedNumber p;
  p.text = field;
  p.value = std::strtod(field.c_str(), &end);
  if (field.empty() || end == nullptr || *end != '\0')
    throw InputError(file + " line " + std::to_string(line) + ": column " + column +
                     " must be a number, got \"" + field + "\"");
  return p;
}

std::string where(const Row& r, const std::vector<std::string>& header) {
  std::string call = r.fields.empty() ? "?" : r.fields[0];
  std::string text = "call " + call;
  std::string detail_text;
  for (std::size_t k = 0; k < header.size() && k < r.fields.size(); ++k) {
    if (header[k] == "iter") detail_text = "iteration " + r.fields[k] + detail_text;
    if (header[k] == "kind") detail_text += ", " + r.fields[k];
  }
  return detail_text.empty() ? text : text + " (" + detail_text + ")";
}

}  // namespace

Comparison compare_traces(std::string_view a_text, std::string_view b_text, const Tolerance& tol) {
  check_tolerance(tol);
  Comparison c;
  c.kind = InputKind::trace;
  const auto a = read_rows(a_text);
  const auto b = read_rows(b_text);
  if (a.empty() || b.empty()) throw InputError("a trace must have a header line");
  const auto& header = a[0].fields;
  if (header != b[0].fields) {
    ++c.text_differ;
    auto first_line = [](std::string_view t) {
      return "\"" + detail::trim(t.substr(0, t.find('\n'))) + "\"";
    };
    detail::note_divergence(c, {"header", "columns", first_line(a_text), first_line(b_text),
                                a[0].line, b[0].line});
    return c;
  }
  for (const auto* rows : {&a, &b})
    for (std::size_t r = 1; r < rows->size(); ++r)
      if ((*rows)[r].fields.size() != header.size())
        throw InputError(std::string(rows == &a ? "A" : "B") + " line " +
                         std::to_string((*rows)[r].line) + ": " +
                         std::to_string((*rows)[r].fields.size()) + " fields, the header has " +
                         std::to_string(header.size()));
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t r = 1; r < n; ++r) {
    const Row& x = a[r];
    const Row& y = b[r];
    for (std::size_t k = 0; k < header.size(); ++k) {
      const std::string& col = header[k];
      if (exact_column(col)) {
        if (x.fields[k] != y.fields[k]) {
          ++c.text_differ;
          detail::note_divergence(c, {where(x, header), col, x.fields[k], y.fields[k], x.line, y.line});
        }
        continue;
      }
      const auto p = parse_field(x.fields[k], "A", x.line, col);
      const auto q = parse_field(y.fields[k], "B", y.line, col);
      if (detail::numbers_differ(p, q, tol, false, c))
        detail::note_divergence(c, {where(x, header), quantity(col), p.text, q.text, x.line, y.line});
    }
  }
  for (std::size_t r = n; r < a.size(); ++r) {
    ++c.text_differ;
    detail::note_divergence(c, {where(a[r], header), "call", "row " + std::to_string(a[r].line),
                                "(missing)", a[r].line, 0});
  }
  for (std::size_t r = n; r < b.size(); ++r) {
    ++c.text_differ;
    detail::note_divergence(c, {where(b[r], header), "call", "(missing)",
                                "row " + std::to_string(b[r].line), 0, b[r].line});
  }
  return c;
}

}  // namespace conmin_diff
