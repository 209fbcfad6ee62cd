# propopt_base: what every library of app/ shares: the error kinds and their exit codes (errors.hpp),
# the one table of allowed input ranges (input_ranges.hpp) and the size limits of input
# (input_limits.hpp). No files, no JSON.
add_library(propopt_base
  src/input_limits.cpp
  src/input_ranges.cpp)
target_include_directories(propopt_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(propopt_base PRIVATE ${PROPOPT_WARNINGS})
target_link_libraries(propopt_base PUBLIC propopt::common)
