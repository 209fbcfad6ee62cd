# propopt_formats: generic input files (size-checked reading, JSON blocks with ranges, CSV tables,
# JSON numbers) and the reference data folder shipped with propopt.
propopt_library(propopt_formats
  SOURCES
    src/csv.cpp
    src/input_file.cpp
    src/json_block.cpp
    src/reference_data.cpp
  PUBLIC propopt_base propopt::common nlohmann_json::nlohmann_json)
# The shipped defaults (reference/cases/default.json, reference/paper-tables.csv) are found next
# to the executable (reference_data.cpp): <build>/share/propopt/reference links to the checkout's
# reference/, and `cmake --install` copies reference/ to <prefix>/share/propopt/reference.
include(GNUInstallDirs)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/propopt)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/reference ${PROJECT_BINARY_DIR}/share/propopt/reference
  SYMBOLIC)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/reference/ DESTINATION ${CMAKE_INSTALL_DATADIR}/propopt/reference)
