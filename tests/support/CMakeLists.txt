# The support the suites share: the reference files of reference/ (legacy_reference) and a runner of
# the real executable with its temporary folders (cli_runner).
add_library(legacy_reference STATIC legacy_reference.cpp)
target_compile_options(legacy_reference PRIVATE ${PROPOPT_WARNINGS})
target_include_directories(legacy_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# Tests that drive the real executable: propopt must be built before they run.
add_library(cli_runner STATIC cli_run.cpp)
target_compile_options(cli_runner PRIVATE ${PROPOPT_WARNINGS})
target_include_directories(cli_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cli_runner PUBLIC nlohmann_json::nlohmann_json)
target_compile_definitions(cli_runner PRIVATE PROPOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PROPOPT_BINARY="$<TARGET_FILE:propopt>")
