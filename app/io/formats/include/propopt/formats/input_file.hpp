// The one way propopt reads an input file and parses JSON, the same for every reader (case files,
// plate cases, CONMIN problem files, CSV tables, conmin-diff's printouts):
//   * a file must exist and be a regular file (a folder, /dev/zero or a FIFO is refused before
//     anything is read) and be at most limits::kMaxInputFileBytes (checked from its size first);
//   * JSON is strict: a duplicate key, content after the document (a second document, garbage),
//     nesting deeper than kMaxJsonDepth, a string or key over kMaxJsonStringBytes or holding a NUL,
//     an array over kMaxJsonArrayItems, and a number beyond the double range ("1e999") are errors
//     naming the key path where they occur; comments (// and /* */) are allowed everywhere.
// Every failure is an InputError starting with the file's name (or `origin`).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "propopt/base/input_limits.hpp"

namespace propopt {

// The whole file as bytes. `what` names it in messages ("case file", "airfoil.table").
std::string read_input_file(const std::filesystem::path& path, const std::string& what,
                            std::uintmax_t max_bytes = limits::kMaxInputFileBytes);

// JSON text parsed strictly (see above); `origin` starts every message ("cases/x.json").
nlohmann::json parse_strict_json(const std::string& text, const std::string& origin);

// read_input_file then parse_strict_json.
nlohmann::json read_strict_json_file(const std::filesystem::path& path, const std::string& what);

}  // namespace propopt
