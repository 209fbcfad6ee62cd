# Hostile input through the real executable: each bad input gets exit 2
# (or 3 for a failed analysis) and a message naming the field, before anything large is read or
# allocated. Like tests/cli, these run `propopt` as a process and link no app library.
propopt_add_test(robustness_tests LABELS unit SOURCES bad_input_test.cpp
  LIBS cli_runner nlohmann_json::nlohmann_json)
add_dependencies(robustness_tests propopt)
