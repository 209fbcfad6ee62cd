# The comparison of `propopt conmin` with the legacy Fortran CONMIN runs in
# reference/conmin-legacy/ (legacy), and the two support libraries the other suites share: the
# reference files (legacy_reference) and a runner of the real executable (legacy_cli_run).
add_library(legacy_reference STATIC legacy_reference.cpp)
target_compile_options(legacy_reference PRIVATE ${PROPOPT_WARNINGS})
target_include_directories(legacy_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# Tests that drive the real executable: propopt must be built before they run.
add_library(legacy_cli_run STATIC cli_run.cpp)
target_compile_options(legacy_cli_run PRIVATE ${PROPOPT_WARNINGS})
target_include_directories(legacy_cli_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(legacy_cli_run PUBLIC nlohmann_json::nlohmann_json)
target_compile_definitions(legacy_cli_run PRIVATE PROPOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PROPOPT_BINARY="$<TARGET_FILE:propopt>")

propopt_add_test(conmin_legacy_tests LABELS legacy SOURCES legacy_cli_test.cpp
  LIBS legacy_reference legacy_cli_run nlohmann_json::nlohmann_json)
add_dependencies(conmin_legacy_tests propopt)
