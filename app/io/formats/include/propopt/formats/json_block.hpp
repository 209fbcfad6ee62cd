// The one checked accessor of propopt's JSON input (case files: the bem blocks and the coupled
// case's): every value is looked up by key, its type and range checked (input_ranges.hpp), and
// unknown keys rejected; messages name the full key path ("propeller.blades").
#pragma once

#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_ranges.hpp"

namespace propopt {

class JsonBlock {
 public:
  JsonBlock(const nlohmann::json& object, std::string where);

  const std::string& where() const { return where_; }  // the key path of this object
  std::string path(const std::string& key) const { return where_.empty() ? key : where_ + "." + key; }
  bool has(const std::string& key) const;
  const nlohmann::json& at(const std::string& key) const;  // InputError "<path> is missing"

  double number(const std::string& key) const;
  // The number at key; InputError "<path> must be in <range> (got v)" outside range (required key).
  double number_in(const std::string& key, const InputRange& range) const;
  std::optional<double> optional_number(const std::string& key) const;
  double number_or(const std::string& key, double fallback) const;
  int integer(const std::string& key) const;
  int integer_or(const std::string& key, int fallback) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  bool is_object(const std::string& key) const { return has(key) && object_.at(key).is_object(); }
  bool is_text(const std::string& key) const { return has(key) && object_.at(key).is_string(); }
  // A list of numbers ("<path>[i] must be a number"), or of objects (each a JsonBlock "<path>[i]").
  std::vector<double> number_list(const std::string& key) const;
  std::vector<JsonBlock> block_list(const std::string& key) const;
  std::vector<std::string> text_list(const std::string& key) const;  // "<path>[i] must be a string"
  bool boolean(const std::string& key) const;
  std::vector<std::string> keys() const;  // in the object's order
  std::size_t size() const { return object_.size(); }
  std::string text(const std::string& key) const;
  std::string text_or(const std::string& key, const std::string& fallback) const;
  // The value, or fallback when absent; InputError "<path> must be in <range> (got v)" outside it.
  double number_in(const std::string& key, double fallback, const InputRange& range) const;
  int integer_in(const std::string& key, int fallback, const CountRange& range) const;
  // One of the named values, or fallback when absent; InputError listing the names otherwise.
  template <class Enum>
  Enum choice(const std::string& key, Enum fallback, const std::vector<std::pair<std::string, Enum>>& options) const {
    if (!has(key)) return fallback;
    const std::string v = text(key);
    std::string list;
    for (const auto& [name, value] : options) {
      if (name == v) return value;
      list += (list.empty() ? "" : ", ") + name;
    }
    throw InputError(path(key) + " must be one of " + list + " (got \"" + v + "\")");
  }
  // The same object under another name in messages.
  JsonBlock renamed(std::string where) const { return JsonBlock(object_, std::move(where)); }
  // The nested object at key (InputError unless it is an object).
  JsonBlock block(const std::string& key) const { return JsonBlock(at(key), path(key)); }

  // InputError naming every key not in `allowed` (typos must not pass silently).
  void reject_unknown(const std::set<std::string>& allowed) const;

 private:
  const nlohmann::json& object_;
  std::string where_;
};

// InputError "<path> must be <condition> (got <value>)" unless ok.
void require_input(bool ok, const std::string& path, const std::string& condition, double value);

}  // namespace propopt
