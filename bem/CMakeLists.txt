# bem: blade element analysis of a propeller (kinematic inflow and blade element momentum theory)
# on geometry and section data given as rows; it reads no files (app/io/case_formats does). Installed with
# `cmake --install` as the CMake package bem (find_package(bem) ; target_link_libraries(app PRIVATE
# bem::bem)) and the pkg-config file bem.pc.
add_library(bem
  src/analysis.cpp
  src/inflow_momentum.cpp
  src/propeller.cpp
  src/section_drag_polar.cpp
  src/section_linear.cpp
  src/section_table.cpp)
add_library(bem::bem ALIAS bem)
target_include_directories(bem PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(bem PUBLIC cxx_std_20)
target_compile_options(bem PRIVATE ${PROPOPT_WARNINGS})
# propopt::common (header-only) is used inside bem's sources only: an installed bem needs nothing.
target_link_libraries(bem PRIVATE $<BUILD_INTERFACE:propopt::common>)

propopt_install_library(bem
  DESCRIPTION "Blade element analysis of a propeller (kinematic inflow, blade element momentum theory)")
