// The checked accessor of JSON input (json_block.hpp).
#include "propopt/formats/json_block.hpp"
#include "propopt/common/number_text.hpp"

#include <cmath>
#include <sstream>

namespace propopt {

void require_input(bool ok, const std::string& path, const std::string& condition, double value) {
  if (!ok) throw InputError(path + " must be " + condition + " (got " + precise_number_text(value) + ")");
}

JsonBlock::JsonBlock(const nlohmann::json& object, std::string where) : object_(object), where_(std::move(where)) {
  if (!object_.is_object()) throw InputError((where_.empty() ? "the case file" : where_) + " must be a JSON object");
}

bool JsonBlock::has(const std::string& key) const { return object_.contains(key) && !object_.at(key).is_null(); }

const nlohmann::json& JsonBlock::at(const std::string& key) const {
  if (!has(key)) throw InputError(path(key) + " is missing");
  return object_.at(key);
}

double JsonBlock::number(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_number()) throw InputError(path(key) + " must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(path(key) + " must be a finite number");
  return d;
}

std::optional<double> JsonBlock::optional_number(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return number(key);
}

double JsonBlock::number_or(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

int JsonBlock::integer(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_number_integer()) throw InputError(path(key) + " must be an integer");
  const auto i = v.get<long long>();
  if (i < -1000000000LL || i > 1000000000LL) throw InputError(path(key) + " is out of range");
  return static_cast<int>(i);
}

int JsonBlock::integer_or(const std::string& key, int fallback) const { return has(key) ? integer(key) : fallback; }

bool JsonBlock::boolean_or(const std::string& key, bool fallback) const { return has(key) ? boolean(key) : fallback; }

std::string JsonBlock::text(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_string()) throw InputError(path(key) + " must be a string");
  return v.get<std::string>();
}

std::string JsonBlock::text_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

double JsonBlock::number_in(const std::string& key, double fallback, const InputRange& range) const {
  if (!has(key)) return fallback;
  const double x = number(key);
  check_range(range, x, path(key));
  return x;
}

double JsonBlock::number_in(const std::string& key, const InputRange& range) const {
  const double x = number(key);
  check_range(range, x, path(key));
  return x;
}

int JsonBlock::integer_in(const std::string& key, int fallback, const CountRange& range) const {
  if (!has(key)) return fallback;
  const int x = integer(key);
  check_count(range, x, path(key));
  return x;
}

std::vector<double> JsonBlock::number_list(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_array()) throw InputError(path(key) + " must be a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string where = path(key) + "[" + std::to_string(i) + "]";
    if (!v[i].is_number()) throw InputError(where + " must be a number");
    out.push_back(v[i].get<double>());
    if (!std::isfinite(out.back())) throw InputError(where + " must be a finite number");
  }
  return out;
}

std::vector<JsonBlock> JsonBlock::block_list(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_array()) throw InputError(path(key) + " must be a list of objects");
  std::vector<JsonBlock> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.emplace_back(v[i], path(key) + "[" + std::to_string(i) + "]");
  return out;
}

std::vector<std::string> JsonBlock::text_list(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_array()) throw InputError(path(key) + " must be a list of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string()) throw InputError(path(key) + "[" + std::to_string(i) + "] must be a string");
    out.push_back(v[i].get<std::string>());
  }
  return out;
}

bool JsonBlock::boolean(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_boolean()) throw InputError(path(key) + " must be true or false");
  return v.get<bool>();
}

std::vector<std::string> JsonBlock::keys() const {
  std::vector<std::string> out;
  for (const auto& [key, value] : object_.items()) out.push_back(key);
  return out;
}

void JsonBlock::reject_unknown(const std::set<std::string>& allowed) const {
  for (const auto& [key, value] : object_.items()) {
    if (allowed.count(key)) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw InputError(path(key) + " is not a known key (allowed: " + list + ")");
  }
}

}  // namespace propopt
