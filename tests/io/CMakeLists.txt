# The file formats: case readers, all-or-nothing output folders, figures, CONMIN problem files.
propopt_add_test(io_tests LABELS unit
  SOURCES case_test.cpp bem_case_reader_test.cpp plot_test.cpp plot_batch_test.cpp atomic_output_test.cpp conmin_problem_test.cpp
  LIBS propopt_io legacy_reference legacy_cli_run)
target_include_directories(io_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/bem ${PROJECT_SOURCE_DIR}/tests/coupling)
add_dependencies(io_tests propopt)
