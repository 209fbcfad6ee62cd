// The coupled-analysis case file (JSON) read into the typed Case of case.hpp: the bem blocks
// "propeller", "airfoil", "operating", "analysis" (bem_case.hpp) plus "material", "metal",
// "laminate", "structure" and "aeroelastic". Unknown keys are rejected; every error is an
// InputError naming the key path ("structure.pitch_axis_over_c must be in [0, 1] (got 1.3)").
// Every key, its range and its default: the table of app/coupling/include/propopt/coupling/case_keys.hpp (docs/case-format.md).
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "propopt/coupling/case.hpp"
#include "propopt/coupling/case_settings.hpp"
#include "propopt/formats/json_block.hpp"

namespace propopt {

// allow_large (`--allow-large`): accept a blade mesh (analysis.elements x structure.chord_elements)
// whose band stiffness matrix exceeds limits::kMaxWorkBytes; the estimate then goes to stderr.
Case load_case(const std::filesystem::path& path, bool allow_large = false);  // throws InputError naming the key path
// The same from the file's parsed JSON (errors prefixed with the file name).
Case load_case(const std::filesystem::path& path, const nlohmann::json& j, bool allow_large = false);
// The same from JSON built in code (relative data paths resolve against case_dir).
Case case_from_json(const nlohmann::json& j, const std::filesystem::path& case_dir, bool allow_large = false);

// Writes a typed edit (case_settings.hpp) into case JSON at its dotted key path, creating the
// objects on the way, so that a case file written out reruns the edited case.
void record_setting(nlohmann::json& case_json, const CaseSetting& setting);
nlohmann::json::json_pointer case_key_pointer(const std::string& key);  // "a.b" -> "/a/b"

// The case JSON with its data file paths (propeller.stations_csv, airfoil.table) absolute, resolved
// against case_dir: a copy of it may be written to any folder and read from there.
nlohmann::json with_absolute_paths(nlohmann::json case_json, const std::filesystem::path& case_dir);
// The ply strengths of a "strengths" block (Xt, Xc, Yt, Yc, S12 in Pa, each > 0) and the "density"
// of a material block (kg/m^3, in (0, 1e5]; fallback when absent): the case's "material" block and
// the constrained study's (reference/constrained-study.json) read them alike.
fem::Strengths read_strengths(const JsonBlock& b);
double read_density(const JsonBlock& b, double fallback);

Case default_case();                                 // reference/cases/default.json of the source tree
std::filesystem::path default_case_path();

}  // namespace propopt
