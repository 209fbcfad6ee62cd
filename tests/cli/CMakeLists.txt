# The command line: each subcommand run as a process (exit codes, messages, files written). The
# cli is tested through the `propopt` executable only, so these tests link no app library: just
# the test support of tests/support (the runner, the reference readers) and nlohmann_json to read
# what the commands wrote.
propopt_add_test(cli_tests LABELS unit
  SOURCES commands_test.cpp cli_bem_test.cpp conmin_cli_test.cpp case_overrides_test.cpp plate_cli_test.cpp
          reproduce_timings_test.cpp hostile_strings_test.cpp
  LIBS legacy_reference cli_runner nlohmann_json::nlohmann_json)
add_dependencies(cli_tests propopt)

# The lessons of examples/ and the teaching additions of `propopt conmin`.
propopt_add_test(teaching_lessons_tests LABELS unit SOURCES teaching_lessons_test.cpp
  LIBS legacy_reference cli_runner nlohmann_json::nlohmann_json)
add_dependencies(teaching_lessons_tests propopt)
