# propopt_cli and the `propopt` executable: one file per subcommand (CLI11) that reads its options,
# calls io and studies, and maps errors to exit codes; nothing else.
propopt_library(propopt_cli
  SOURCES
    src/case_options.cpp
    src/cmd_analyze.cpp
    src/cmd_bem.cpp
    src/cmd_conmin.cpp
    src/cmd_conmin_diff.cpp
    src/cmd_optimize.cpp
    src/cmd_plate.cpp
    src/cmd_reproduce.cpp
    src/cmd_study.cpp
    src/cmd_sweep.cpp
    src/comma_list.cpp
    src/optimize_command.cpp
  PUBLIC propopt_studies conmin_lab CLI11::CLI11 conmin_diff
  PRIVATE propopt_mpi)

add_executable(propopt src/main.cpp)
target_compile_options(propopt PRIVATE ${PROPOPT_WARNINGS})
target_compile_definitions(propopt PRIVATE PROPOPT_VERSION="${PROJECT_VERSION}")
target_include_directories(propopt PRIVATE ${MUPARSER_INCLUDE_DIR})  # main() names muparser's error
target_link_libraries(propopt PRIVATE propopt_cli)
# The executable lands at <build>/propopt so that README commands can name it.
set_target_properties(propopt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS propopt RUNTIME DESTINATION bin)
