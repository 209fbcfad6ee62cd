# propopt_common: header-only helpers that fem and bem both need (they link nothing of each other):
# every number format of propopt's texts (number_text.hpp: their error messages, app's files),
# the checked text stream of output files (also app/);
# app: printable(), user text made safe for a terminal.
add_library(propopt_common INTERFACE)
add_library(propopt::common ALIAS propopt_common)
target_include_directories(propopt_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
