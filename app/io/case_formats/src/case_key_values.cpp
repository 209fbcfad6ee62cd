// Values of a case file read through the table of case keys (case_key_values.hpp).
#include "propopt/case_formats/case_key_values.hpp"

#include <string>

namespace propopt {
namespace {

double checked_number(const JsonBlock& b, const CaseKey& k, const std::string& name) {
  const double x = b.number(name);
  check_key_value(k, x, b.path(name));
  return x;
}

}  // namespace

void reject_keys_not_in_table(const JsonBlock& b, std::string_view block, unsigned format, std::string_view variant) {
  b.reject_unknown(keys_of_block(block, format, variant));
}

double key_number(const JsonBlock& b, std::string_view key, double fallback) {
  return key_number_named(b, key, std::string(case_key(key).name()), fallback);
}

double key_number_named(const JsonBlock& b, std::string_view key, const std::string& name, double fallback) {
  return b.has(name) ? checked_number(b, case_key(key), name) : fallback;
}

double key_number(const JsonBlock& b, std::string_view key) {
  const CaseKey& k = case_key(key);
  return checked_number(b, k, std::string(k.name()));
}

int key_count(const JsonBlock& b, std::string_view key, int fallback) {
  const CaseKey& k = case_key(key);
  const std::string name(k.name());
  if (!b.has(name)) return fallback;
  const int x = b.integer(name);
  check_key_count(k, x, b.path(name));
  return x;
}

}  // namespace propopt
