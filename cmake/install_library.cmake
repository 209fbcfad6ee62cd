# propopt_install_library(<target> DESCRIPTION <text> [DEPENDENCIES "<find_dependency arguments>"...]
#   [PKGCONFIG_REQUIRES <pc names>] [PKGCONFIG_LIBS <flags>])
# Makes a library of the propopt build installable the way conmin is (conmin/CMakeLists.txt):
# the library and include/<target>/ under the prefix, the CMake package <target> (find_package
# (<target>) gives <target>::<target>; <libdir>/cmake/<target>/) and the pkg-config file
# <target>.pc, one for the build tree (<build>/<folder>/pkgconfig) and one for the install tree
# (conmin_write_pkgconfig, conmin/cmake/pkgconfig.cmake). The library is a static archive by
# default, so the package's dependencies are those of its link line: PKGCONFIG_LIBS are the
# system libraries a program linking it needs, DEPENDENCIES the find_dependency() calls of its
# CMake package.
function(propopt_install_library target)
  cmake_parse_arguments(LIB "" "DESCRIPTION;PKGCONFIG_REQUIRES;PKGCONFIG_LIBS" "DEPENDENCIES" ${ARGN})
  install(TARGETS ${target} EXPORT ${target}Targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/${target} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set(package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/${target})
  install(EXPORT ${target}Targets NAMESPACE ${target}:: DESTINATION ${package_dir})

  set(LIBRARY_NAME ${target})
  set(LIBRARY_FIND_DEPENDENCIES "")
  foreach(d IN LISTS LIB_DEPENDENCIES)
    string(APPEND LIBRARY_FIND_DEPENDENCIES "find_dependency(${d})\n")
  endforeach()
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/libraryConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/${target}Config.cmake INSTALL_DESTINATION ${package_dir})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/${target}ConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${target}Config.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/${target}ConfigVersion.cmake DESTINATION ${package_dir})

  conmin_write_pkgconfig(NAME ${target} DESCRIPTION "${LIB_DESCRIPTION}" TARGETS ${target}
    SYSTEM_LIBS "${LIB_PKGCONFIG_LIBS}" REQUIRES "${LIB_PKGCONFIG_REQUIRES}" VERSION ${PROJECT_VERSION}
    INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR}/pkgconfig)
endfunction()
