# The coupled analysis: load transfer, plate model, fixed-point loop, laminate notation.
propopt_add_test(coupling_tests LABELS unit
  SOURCES laminate_spec_test.cpp fixed_point_test.cpp blade_structure_test.cpp coupled_test.cpp
          centrifugal_test.cpp
  LIBS propopt_coupling)
# The proxy data are read by the bem tests' helper (tests/bem), not by app/io.
target_include_directories(coupling_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/bem)
