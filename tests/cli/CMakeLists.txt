# The command line: each subcommand run as a process (exit codes, messages, files written).
propopt_add_test(cli_tests LABELS unit
  SOURCES commands_test.cpp cli_bem_test.cpp conmin_cli_test.cpp case_overrides_test.cpp reproduce_timings_test.cpp
  LIBS propopt_io legacy_reference legacy_cli_run nlohmann_json::nlohmann_json)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/bem)
add_dependencies(cli_tests propopt)

# The lessons of examples/ and the teaching additions of `propopt conmin` (issue 12).
propopt_add_test(teaching_lessons_tests LABELS unit SOURCES teaching_lessons_test.cpp
  LIBS legacy_reference legacy_cli_run nlohmann_json::nlohmann_json)
add_dependencies(teaching_lessons_tests propopt)
