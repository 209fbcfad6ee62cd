# conmin_diff: comparison of two CONMIN printouts or call traces within a tolerance (the library
# behind `propopt conmin-diff`); depends only on the C++ standard library.
add_library(conmin_diff src/printed_numbers.cpp src/printout_lines.cpp src/printout_names.cpp
  src/printout_blocks.cpp src/printout_compare.cpp src/trace_compare.cpp src/compare.cpp)
target_include_directories(conmin_diff PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(conmin_diff PUBLIC cxx_std_20)
target_compile_options(conmin_diff PRIVATE ${PROPOPT_WARNINGS})
