// The one table of the case file's keys: every key a case file may hold, with its type, its allowed
// range or words, its default, its unit and its meaning. The case readers (app/io/case_file.cpp,
// bem_case.cpp, optimize_settings.cpp) take the keys a block allows and the range of each value from
// it, the typed edits (case_settings.hpp) check their values through it, and docs/case-format.md is
// written from it (case_keys_markdown; a test fails when the page differs). Ranges shared with the
// command line (--rpm, --chord-scale) stay named in input_ranges.hpp and are referenced here.
#pragma once

#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "propopt/base/input_ranges.hpp"

namespace propopt {

// What a key holds in the JSON.
enum class KeyType {
  block,         // an object of further keys
  blocks,        // a list of objects ("propeller.stations", "optimization.constraints")
  number,        // a finite number
  integer,       // a whole number
  numbers,       // a list of numbers
  number_or_numbers,  // one number or a list of numbers ("operating.J", "optimization.start_deg")
  boolean,       // true or false
  word,          // one of the allowed words
  text,          // free text (a name, a file path, a stacking sequence)
  any,           // anything: not read ("notes")
};

// The format that accepts the key: the coupled case (analyze, sweep, optimize, ...) and the blade
// element case of `propopt bem`, whose blocks are the coupled case's first four.
enum KeyFormat : unsigned { kCoupledCase = 1u, kBemCase = 2u, kBothCases = 3u };

// How a refused value is worded. Every message names the key and the allowed range; the wordings
// that are not the plain one are those the readers have always written (tests and scripts match
// them), kept as they are.
enum class RangeWording {
  plain,          // "<key> must be in <range> (got <v>)", 6 significant digits
  unit_after_key, // "<key> (<unit>) must be in <range> (got <v>)"
  precise,        // "<key> must be in <range>[ <unit>] (got <v>)", 10 significant digits
  dots,           // "<key> must be in <lo>..<hi> (got <n>)" (a count)
  greater,        // "<key> must be > <lo> (got <v>)", 10 significant digits (no upper bound)
};

// Who checks the value: the case reader through this table, the reader's own code (words, rules
// across keys, the constraints' wordings), or bem below app, whose message the reader passes on.
// Where it is not the table, the table documents the check and tests/io/case_keys_test.cpp checks
// that both agree.
enum class CheckedBy { table, bem, reader };

struct CaseKey {
  std::string_view key;        // dotted path; "[]" marks the entries of a list, "<NAME>" any name
  KeyType type;
  unsigned formats;            // KeyFormat bits
  std::string_view variant;    // the block's form it belongs to ("linear", "table"; a constraint's type); empty: every form
  InputRange range{};          // number, numbers: the allowed interval (has_range)
  bool has_range = false;
  CountRange count{};          // integer: the allowed counts (has_count)
  bool has_count = false;
  std::string_view words;      // word: the allowed words, separated by '|'
  std::string_view fallback;   // the default as the page shows it ("required", "none": optional without default)
  std::string_view unit;
  std::string_view meaning;
  RangeWording wording = RangeWording::plain;
  CheckedBy checked_by = CheckedBy::table;

  std::string_view name() const;    // the last component: "rpm" of "operating.rpm"
  std::string_view parent() const;  // "operating" ("" for a top-level key)
  std::string allowed_text() const; // "(0, 10]", "[1, 16]", "clip, flat_plate", "" when unchecked
};

// The items of a '|'-separated list of the table ("clip|flat_plate": the words, the forms), and the
// same list as the messages and the page write it ("clip, flat_plate").
std::vector<std::string_view> bar_list(std::string_view list);
std::string comma_list(std::string_view list);

// Every key, in the order of docs/case-format.md.
std::span<const CaseKey> case_keys();

// The entry of `key` (a dotted path as in the table); std::logic_error when the table has none:
// a reader naming a key the table lacks is a programming error, caught by the tests.
const CaseKey& case_key(std::string_view key);

// The names a block allows (the keys whose parent is `block`), for JsonBlock::reject_unknown: of the
// given format and, where variant is not empty, only the block's form `variant` and every form's keys.
std::set<std::string> keys_of_block(std::string_view block, unsigned format = kCoupledCase, std::string_view variant = {});

// InputError naming `what` (the key path as the file has it, e.g. "operating.J[2]") and the key's
// range in its wording unless the key's range or counts contain v.
void check_key_value(const CaseKey& key, double v, const std::string& what);
void check_key_count(const CaseKey& key, long long v, const std::string& what);
inline void check_key_value(std::string_view key, double v) { check_key_value(case_key(key), v, std::string(key)); }

// docs/case-format.md: the page written from the table.
std::string case_keys_markdown();

}  // namespace propopt
