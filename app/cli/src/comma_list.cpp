#include "propopt/cli/comma_list.hpp"

#include <algorithm>

#include "propopt/base/errors.hpp"

namespace propopt {

std::vector<std::string> split_list(const std::string& text, const std::string& option) {
  std::vector<std::string> items;
  if (text.empty()) return items;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    if (end == begin)
      throw InputError(option + ": item " + std::to_string(items.size() + 1) + " of \"" + text +
                       "\" is empty (a comma list is name,name,...)");
    items.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return items;
}

}  // namespace propopt
