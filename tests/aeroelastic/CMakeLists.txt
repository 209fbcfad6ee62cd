# The coupled aeroelastic analysis (app/): the laminate notation, the fixed-point loop, the blade
# plate model and load transfer, the coupled runs of the default case, the commands.
propopt_add_test(aeroelastic_tests LABELS unit
  SOURCES laminate_spec_test.cpp fixed_point_test.cpp blade_structure_test.cpp coupled_test.cpp
          case_test.cpp commands_test.cpp centrifugal_test.cpp
  LIBS propopt_app)
