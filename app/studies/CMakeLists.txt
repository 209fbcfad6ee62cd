# propopt_studies: what is computed with the coupled analysis and the other tools: sweeps, ply-angle
# optimizations, calibration, landscapes, comparison with the paper, reproduction and its report.
# search/: `propopt study search`, the hypotheses' product scored on what it was not fitted to.
file(GLOB STUDIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/search/*.cpp)
add_library(propopt_studies ${STUDIES_SOURCES})
target_include_directories(propopt_studies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/search)
target_compile_options(propopt_studies PRIVATE ${PROPOPT_WARNINGS})
target_link_libraries(propopt_studies PUBLIC propopt_io propopt_coupling conmin::conmin PRIVATE Threads::Threads)
