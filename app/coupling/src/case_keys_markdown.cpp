// docs/case-format.md written from the table of case keys (case_keys.hpp).
#include <string>

#include "propopt/coupling/case_keys.hpp"

namespace propopt {
namespace {

std::string_view type_text(KeyType type) {
  switch (type) {
    case KeyType::block: return "object";
    case KeyType::blocks: return "list of objects";
    case KeyType::number: return "number";
    case KeyType::integer: return "integer";
    case KeyType::numbers: return "list of numbers";
    case KeyType::number_or_numbers: return "number or list of numbers";
    case KeyType::boolean: return "true or false";
    case KeyType::word: return "word";
    case KeyType::text: return "text";
    case KeyType::any: return "any";
  }
  return "";
}

// A table cell: '|' would end it.
std::string cell(std::string_view text) {
  std::string out;
  for (const char ch : text) {
    if (ch == '|') out += "\\|";
    else out += ch;
  }
  return out;
}

std::string code(std::string_view text) { return text.empty() ? std::string() : "`" + std::string(text) + "`"; }

std::string key_cell(const CaseKey& k) {
  std::string out = code(k.key);
  if (k.variant.empty()) return out;
  const std::string forms = comma_list(k.variant);
  const bool constraint = k.parent() == "optimization.constraints[]";
  return out + " (" + (constraint ? "type " : "model ") + forms + ")";
}

std::string allowed_cell(const CaseKey& k) {
  if (k.type == KeyType::word) {
    std::string out;
    for (const std::string_view word : bar_list(k.words)) out += (out.empty() ? "" : ", ") + code(word);
    return out;
  }
  return code(k.allowed_text());
}

constexpr std::string_view kIntroduction =
    "# Case file format\n"
    "\n"
    "<!-- Written from the table of case keys, app/coupling/src/case_keys.cpp: do not edit by hand. After a change of the\n"
    "     table, write it again with\n"
    "     PROPOPT_WRITE_CASE_FORMAT=1 build/tests/io/io_tests --gtest_filter='CaseKeyTable.*'\n"
    "     (the test CaseKeyTable.DocsPageIsWrittenFromTheTable fails while the page differs). -->\n"
    "\n"
    "A case file is one JSON object: the propeller, its section data, the operating state and the blade\n"
    "element analysis, then the composite ply, the metal reference blade, the laminate, the plate model,\n"
    "the aeroelastic loop and the optimization. `propopt analyze`, `sweep`, `optimize`, `reproduce` and\n"
    "`study` read the whole case (default: `reference/cases/default.json`); `propopt bem` reads a case of\n"
    "the first four blocks and `description` only. Every key is listed below with its type, the values\n"
    "allowed, its default (\"required\": the file must give it; \"none\": optional, absent by default), its\n"
    "unit and its meaning.\n"
    "\n"
    "Unknown keys are refused, and so is a value of the wrong type or outside the range shown: the\n"
    "message names the key path and the range (`operating.rpm must be in [1, 1e+06) (got 0.5)`,\n"
    "`structure.solver must be one of banded_lapack, sparse_cholesky, banded_condensed (got \"lu\")`) and\n"
    "the program exits with 2 before it writes anything. A path with `[]` is a key of each entry of a\n"
    "list; `<variable>` is any variable of the stack and `<NAME>` any of CONMIN's controls. Relative file\n"
    "paths are relative to the case file. The choices behind the defaults are in\n"
    "`reference/ASSUMPTIONS.md`; the command-line overrides (`--rpm`, `--laminate`, `--chord-scale`) are in\n"
    "`docs/cli.md`.\n";

}  // namespace

std::string case_keys_markdown() {
  std::string out(kIntroduction);
  std::string_view section = "-";
  for (const CaseKey& k : case_keys()) {
    const std::string_view top = k.key.substr(0, k.key.find('.'));
    const std::string_view heading = k.parent().empty() && k.type != KeyType::block ? std::string_view("top level") : top;
    if (heading != section) {
      section = heading;
      out += "\n## " + std::string(heading) + "\n\n";
      out += "| key | type | allowed | default | unit | meaning |\n| --- | --- | --- | --- | --- | --- |\n";
    }
    out += "| " + cell(key_cell(k)) + " | " + std::string(type_text(k.type)) + " | " + cell(allowed_cell(k)) + " | " +
           cell(k.fallback) + " | " + cell(k.unit) + " | " + cell(k.meaning) + " |\n";
  }
  return out;
}

}  // namespace propopt
