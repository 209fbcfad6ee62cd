# propopt_base: what every library of app/ shares: the error kinds and their exit codes (errors.hpp),
# the one table of allowed input ranges (input_ranges.hpp) and the size limits of input
# (input_limits.hpp). No files, no JSON.
propopt_library(propopt_base
  SOURCES
    src/input_limits.cpp
    src/input_ranges.cpp
  PUBLIC propopt::common)
