# conmin: the C++ port of NASA's CONMIN (Vanderplaats 1973), usable alone. This file stands on its
# own (cmake -S conmin, or add_subdirectory(conmin) from any project); it reads nothing the
# propopt top level sets except PROPOPT_WARNINGS when that is defined. Consumers:
#   find_package(conmin) ; target_link_libraries(app PRIVATE conmin::conmin)
#   (and conmin::conmin_fortran, the legacy CALL CONMIN entry point, when gfortran is present)
# from a project in any language: C++, C, Fortran (the targets carry the C++ runtime and Threads
# for consumers that do not link with the C++ compiler). Static libraries by default, shared
# ones (versioned sonames) with -DBUILD_SHARED_LIBS=ON.
cmake_minimum_required(VERSION 3.20)
project(conmin VERSION 0.1.0 LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
if(TARGET Threads::Threads)
  set(CONMIN_THREADS_FROM_PARENT TRUE)  # found by the parent project: visible to it already
endif()
find_package(Threads REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/pkgconfig.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/other_languages.cmake)

if(DEFINED PROPOPT_WARNINGS)
  set(CONMIN_WARNINGS ${PROPOPT_WARNINGS})
elseif(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(CONMIN_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
endif()

add_library(conmin
  src/c_api.cpp
  src/direction_kernels.cpp
  src/driver.cpp
  src/feasible_direction.cpp
  src/final_point_check.cpp
  src/finish.cpp
  src/finite_difference.cpp
  src/interpolation.cpp
  src/line_search_constrained.cpp
  src/line_search_unconstrained.cpp
  src/minimize.cpp
  src/observe.cpp
  src/options.cpp
  src/print.cpp
  src/report.cpp
  src/setup.cpp
  src/solver.cpp
  src/unconstrained_direction.cpp
  src/verdict.cpp)
add_library(conmin::conmin ALIAS conmin)
target_include_directories(conmin PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(conmin PUBLIC cxx_std_20)
# The port reproduces the legacy traces bit for bit only without FMA contraction (also when the
# library is built on its own).
target_compile_options(conmin PRIVATE ${CONMIN_WARNINGS} -ffp-contract=off)
conmin_map_source_paths(conmin)
target_link_libraries(conmin PUBLIC Threads::Threads)
conmin_link_cxx_runtime(conmin)
set_target_properties(conmin PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_compile_definitions(conmin PRIVATE CONMIN_VERSION_STRING="${PROJECT_VERSION}")  # conmin_version()
set_target_properties(conmin PROPERTIES EXPORT_NAME conmin)

install(TARGETS conmin EXPORT conminTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/conmin DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The Fortran drop-in (libconmin_fortran) and the ISO_C_BINDING module, only with a Fortran
# compiler; everything else builds without one.
include(CheckLanguage)
check_language(Fortran)
if(CMAKE_Fortran_COMPILER)
  enable_language(Fortran)
  add_subdirectory(fortran)
else()
  message(STATUS "conmin: no Fortran compiler found, libconmin_fortran is not built")
endif()

conmin_share_with_parent()

conmin_write_pkgconfig(NAME conmin DESCRIPTION "C and C++ interface of the CONMIN port"
  TARGETS conmin SYSTEM_LIBS "-lstdc++ -lm -pthread")

install(EXPORT conminTargets NAMESPACE conmin:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/conmin)
# The build tree is a package too: find_package(conmin PATHS <build>/conmin) or conmin_DIR.
export(EXPORT conminTargets NAMESPACE conmin:: FILE ${CMAKE_CURRENT_BINARY_DIR}/conminTargets.cmake)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/conminConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/conminConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/conmin)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/conminConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/conminConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/conminConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/conmin)
