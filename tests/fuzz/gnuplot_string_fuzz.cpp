// Fuzz target: plot::quoted(), the one way a user's string (a problem's name, a label, a key, an
// --out folder) enters a gnuplot script. Oracle: the expression is one line of printable text, and
// read back by gnuplot's rules (single-quoted runs of text without quotes, in which nothing is
// substituted; double-quoted runs of quotes and octal escapes only, which hold no backquote; runs
// joined by ".") it is exactly the string (NUL shown as "?"). A run of any other shape or a
// different value is a finding.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_support.hpp"
#include "propopt/plot/plot.hpp"

namespace {

[[noreturn]] void finding() { std::abort(); }

// Ordinary text from q[i] (the opening quote) to its closing quote; i moves past it.
void read_single_quoted(const std::string& q, std::size_t& i, std::string& value) {
  for (++i; i < q.size() && q[i] != '\''; ++i) value += q[i];
  if (i >= q.size()) finding();
  ++i;
}

// Quotes as themselves and control characters as "\ooo"; i moves past the closing quote.
void read_double_quoted(const std::string& q, std::size_t& i, std::string& value) {
  for (++i; i < q.size() && q[i] != '"';) {
    if (q[i] == '\'') {
      value += '\'', ++i;
      continue;
    }
    if (q[i] != '\\' || i + 3 >= q.size()) finding();
    int code = 0;
    for (std::size_t k = i + 1; k < i + 4; ++k) {
      if (q[k] < '0' || q[k] > '7') finding();
      code = code * 8 + (q[k] - '0');
    }
    if (code == 0 || (code >= 0x20 && code != 0x7f)) finding();
    value += static_cast<char>(code);
    i += 4;
  }
  if (i >= q.size()) finding();
  ++i;
}

// The value of `q` by gnuplot's string rules, for the shapes quoted() writes.
std::string read_back(const std::string& q) {
  std::string value;
  for (std::size_t i = 0; i < q.size();) {
    if (i > 0 && q[i++] != '.') finding();
    if (i >= q.size()) finding();
    if (q[i] == '\'') read_single_quoted(q, i, value);
    else if (q[i] == '"') read_double_quoted(q, i, value);
    else finding();
  }
  return value;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(propopt::fuzz::bytes(data, size));
  const std::string q = propopt::plot::quoted(text);
  for (const char c : q)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) finding();
  std::string expected = text;
  for (char& c : expected)
    if (c == '\0') c = '?';
  if (q == "''" ? !text.empty() : read_back(q) != expected) finding();
  return 0;
}
