# propopt_io: the file formats of propopt: case files and their data CSVs read into typed structs
# (Case, OptimizationSettings), the paper's tables, CONMIN problem files, atomic output, gnuplot figures.
file(GLOB IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(propopt_io ${IO_SOURCES})
target_include_directories(propopt_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${MUPARSER_INCLUDE_DIR})
target_compile_options(propopt_io PRIVATE ${PROPOPT_WARNINGS})
# The shipped defaults (reference/cases/default.json, reference/paper-tables.csv) are found next
# to the executable (reference_data.cpp): <build>/share/propopt/reference links to the checkout's
# reference/, and `cmake --install` copies reference/ to <prefix>/share/propopt/reference.
include(GNUInstallDirs)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/propopt)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/reference ${PROJECT_BINARY_DIR}/share/propopt/reference
  SYMBOLIC)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/reference/ DESTINATION ${CMAKE_INSTALL_DATADIR}/propopt/reference)
target_link_libraries(propopt_io PUBLIC propopt_coupling conmin::conmin nlohmann_json::nlohmann_json
  ${MUPARSER_LIBRARY})
