// Values of a case file read through the table of case keys (app/coupling/include/propopt/coupling/case_keys.hpp): the key
// a block allows, the range of each value and the message that refuses it come from the key's entry,
// so that the reader, its messages and docs/case-format.md cannot drift apart.
#pragma once

#include <string>
#include <string_view>

#include "propopt/coupling/case_keys.hpp"
#include "propopt/formats/json_block.hpp"

namespace propopt {

// InputError naming every key of b not in the table's block `block` (of `format`; where variant is
// given, that form's keys and every form's), as JsonBlock::reject_unknown words it.
void reject_keys_not_in_table(const JsonBlock& b, std::string_view block, unsigned format = kCoupledCase,
                              std::string_view variant = {});

// The number b holds under the key's name (the key's last component); absent: fallback (unchecked:
// a typed default is in range). InputError "<path> must be in <range> ..." in the key's wording.
double key_number(const JsonBlock& b, std::string_view key, double fallback);
double key_number(const JsonBlock& b, std::string_view key);  // required: "<path> is missing"
// The same under another name: a key of the table whose name is any ("laminate.values.<variable>").
double key_number_named(const JsonBlock& b, std::string_view key, const std::string& name, double fallback);
int key_count(const JsonBlock& b, std::string_view key, int fallback);

}  // namespace propopt
