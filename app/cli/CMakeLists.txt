# propopt_cli and the `propopt` executable: one file per subcommand (CLI11) that reads its options,
# calls io and studies, and maps errors to exit codes; nothing else.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(propopt_cli ${CLI_SOURCES})
target_include_directories(propopt_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(propopt_cli PRIVATE ${PROPOPT_WARNINGS})
target_link_libraries(propopt_cli PUBLIC propopt_studies propopt_io CLI11::CLI11 conmin_diff PRIVATE propopt_mpi)

add_executable(propopt main.cpp)
target_compile_options(propopt PRIVATE ${PROPOPT_WARNINGS})
target_compile_definitions(propopt PRIVATE PROPOPT_VERSION="${PROJECT_VERSION}")
target_link_libraries(propopt PRIVATE propopt_cli)
# The executable lands at <build>/propopt so that README commands can name it.
set_target_properties(propopt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS propopt RUNTIME DESTINATION bin)
