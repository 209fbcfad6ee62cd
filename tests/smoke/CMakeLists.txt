propopt_add_test(smoke_tests LABELS unit SOURCES cli_test.cpp LIBS propopt_app)
