# The comparison of `propopt conmin` with the legacy Fortran CONMIN runs in
# reference/conmin-legacy/ (the support libraries are in tests/support).
propopt_add_test(conmin_legacy_tests LABELS legacy SOURCES legacy_cli_test.cpp
  LIBS legacy_reference cli_runner nlohmann_json::nlohmann_json)
add_dependencies(conmin_legacy_tests propopt)
