# propopt_coupling: the coupled aeroelastic analysis of the paper's Fig. 2 (blade plate model, load
# transfer, fixed-point loop) on the typed Case and its typed edits; links only fem and bem, no JSON, no files.
file(GLOB COUPLING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(propopt_coupling ${COUPLING_SOURCES})
target_include_directories(propopt_coupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(propopt_coupling PRIVATE ${PROPOPT_WARNINGS})
target_link_libraries(propopt_coupling PUBLIC fem::fem bem::bem propopt::common)
