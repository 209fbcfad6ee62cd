// Comma-separated option values (`--variants proxy,calibrated`, `--tables 1,2`), shared by the
// subcommands that take lists of names.
#pragma once

#include <string>
#include <vector>

namespace propopt {

// "a,b,c" -> {"a", "b", "c"}: the items between commas. An empty item ("a,,b", ",", "a,") is an
// InputError naming `option` (a stray comma is a typo, not "nothing"); "" is the empty list.
std::vector<std::string> split_list(const std::string& text, const std::string& option);

}  // namespace propopt
