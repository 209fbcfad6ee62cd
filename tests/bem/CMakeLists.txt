propopt_add_test(bem_tests LABELS unit
  SOURCES section_test.cpp propeller_test.cpp element_test.cpp momentum_test.cpp proxy_tr640_test.cpp
          case_reader_test.cpp cli_bem_test.cpp plot_test.cpp
  LIBS propopt_app)
