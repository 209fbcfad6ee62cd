propopt_add_test(smoke_tests LABELS unit SOURCES cli_test.cpp LIBS legacy_cli_run)
add_dependencies(smoke_tests propopt)
