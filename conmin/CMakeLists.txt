# conmin: the C++ port of NASA's CONMIN (Vanderplaats 1973), usable alone:
#   find_package(conmin) ; target_link_libraries(app PRIVATE conmin::conmin)
file(GLOB CONMIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(conmin ${CONMIN_SOURCES})
add_library(conmin::conmin ALIAS conmin)
target_include_directories(conmin PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(conmin PUBLIC cxx_std_20)
# The port reproduces the legacy traces bit for bit only without FMA contraction (also when the
# library is built on its own).
target_compile_options(conmin PRIVATE ${PROPOPT_WARNINGS} -ffp-contract=off)
target_link_libraries(conmin PUBLIC Threads::Threads)
set_target_properties(conmin PROPERTIES EXPORT_NAME conmin)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS conmin EXPORT conminTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/conmin DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT conminTargets NAMESPACE conmin:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/conmin)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/conminConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/conminConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/conmin)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/conminConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/conminConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/conminConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/conmin)
