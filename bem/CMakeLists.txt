# bem: blade element analysis of a propeller (kinematic inflow and blade element momentum theory)
# on geometry and section data given as rows; it reads no files (app/io/case_formats does).
file(GLOB BEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bem ${BEM_SOURCES})
add_library(bem::bem ALIAS bem)
target_include_directories(bem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(bem PRIVATE ${PROPOPT_WARNINGS})
target_link_libraries(bem PRIVATE propopt::common)
