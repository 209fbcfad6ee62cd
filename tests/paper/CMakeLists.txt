# The reproduction of the paper's Tables 1-3 (label paper): the optimization machinery on an
# analytic stand-in, the paper's tables as data, the optimizer checked against a grid of the real
# coupled analysis (the oracle), and the commands' bad-input behaviour.
propopt_add_test(paper_tests LABELS paper
  SOURCES optimize_machinery_test.cpp paper_tables_test.cpp calibration_fit_test.cpp oracle_test.cpp cli_test.cpp
          readme_headline_test.cpp
          constrained_optimize_test.cpp
  LIBS propopt_studies cli_runner)
add_dependencies(paper_tests propopt)

# `propopt optimize` with design constraints through the executable.
propopt_add_test(constrained_cli_tests LABELS paper SOURCES constrained_cli_test.cpp LIBS cli_runner nlohmann_json::nlohmann_json)
add_dependencies(constrained_cli_tests propopt)
