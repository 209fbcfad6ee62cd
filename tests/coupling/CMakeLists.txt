# The default case built in code (coupling_test_case.hpp, header-only), shared with the io tests
# that check reading default.json gives it.
add_library(coupling_test_support INTERFACE)
target_include_directories(coupling_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coupling_test_support INTERFACE propopt_coupling bem_test_support)

# The coupled analysis: load transfer, plate model, fixed-point loop, laminate notation (links only
# propopt_coupling and its test support).
propopt_add_test(coupling_tests LABELS unit
  SOURCES laminate_spec_test.cpp fixed_point_test.cpp blade_structure_test.cpp coupled_test.cpp
          centrifugal_test.cpp
  LIBS coupling_test_support)
