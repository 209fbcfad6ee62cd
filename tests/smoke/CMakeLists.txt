propopt_add_test(smoke_tests LABELS unit SOURCES cli_test.cpp LIBS cli_runner)
add_dependencies(smoke_tests propopt)
