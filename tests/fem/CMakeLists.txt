# fem: laminate mechanics, element checks, Navier benchmarks, cantilever strips, solvers (links
# only fem; the `propopt plate` command line is tested with the cli, tests/cli/plate_cli_test.cpp).
propopt_add_test(fem_tests LABELS unit
  SOURCES laminate_test.cpp navier_benchmark_test.cpp element_test.cpp cantilever_test.cpp solver_test.cpp
          concurrency_test.cpp loads_quadrature_test.cpp interior_condensation_test.cpp
  LIBS fem::fem Threads::Threads)
# Modal analysis: the consistent mass matrix, the eigensolvers, and the published frequencies.
propopt_add_test(fem_modal_tests LABELS unit SOURCES modal_test.cpp modal_validation_test.cpp LIBS fem::fem)
# The solve monitor: the phases a progress display and a stop check see, and that they change nothing.
propopt_add_test(fem_monitor_tests LABELS unit SOURCES solve_monitor_test.cpp LIBS fem::fem)
