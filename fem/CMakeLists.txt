# fem: first-order shear deformation laminated plate finite elements (9-node Lagrange quadrilaterals).
file(GLOB FEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fem ${FEM_SOURCES})
add_library(fem::fem ALIAS fem)
target_include_directories(fem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(fem PRIVATE ${PROPOPT_WARNINGS})
target_link_libraries(fem PUBLIC Eigen3::Eigen PRIVATE LAPACK::LAPACK)
