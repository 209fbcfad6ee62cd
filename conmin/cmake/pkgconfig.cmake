# pkg-config files for the conmin libraries, one for the build tree (<build>/conmin/pkgconfig)
# and one for the install tree (<libdir>/pkgconfig), so that
#   PKG_CONFIG_PATH=<either> pkg-config --libs conmin-fortran
# links a program without CMake. The libraries are static archives by default, so every
# dependency is in Libs (not Libs.private). The install-tree file locates the prefix relative to
# itself (${pcfiledir}), so `cmake --install --prefix <anywhere>` gives a working file.
set(CONMIN_PKGCONFIG_BUILD_DIR ${conmin_BINARY_DIR}/pkgconfig)

# conmin_write_pkgconfig(NAME <pc name> DESCRIPTION <text> TARGETS <targets, link order>
#   SYSTEM_LIBS <flags> [BUILD_INCLUDES <dirs>] [INSTALL_INCLUDES <dirs below includedir>]
#   [REQUIRES <pc names>] [VERSION <v>] [INCLUDE_DIR <source include dir>] [BUILD_DIR <dir>])
# VERSION, INCLUDE_DIR and BUILD_DIR default to conmin's; the propopt build passes its own for the
# fem and bem packages (cmake/install_library.cmake).
function(conmin_write_pkgconfig)
  cmake_parse_arguments(PC "" "NAME;DESCRIPTION;SYSTEM_LIBS;REQUIRES;VERSION;INCLUDE_DIR;BUILD_DIR"
    "TARGETS;BUILD_INCLUDES;INSTALL_INCLUDES" ${ARGN})
  if(NOT PC_VERSION)
    set(PC_VERSION ${conmin_VERSION})
  endif()
  if(NOT PC_INCLUDE_DIR)
    set(PC_INCLUDE_DIR ${conmin_SOURCE_DIR}/include)
  endif()
  if(NOT PC_BUILD_DIR)
    set(PC_BUILD_DIR ${CONMIN_PKGCONFIG_BUILD_DIR})
  endif()
  set(build_libs "")
  set(install_libs "-L\${libdir}")
  foreach(t IN LISTS PC_TARGETS)
    string(APPEND build_libs " -L$<TARGET_FILE_DIR:${t}>")
  endforeach()
  foreach(t IN LISTS PC_TARGETS)
    string(APPEND build_libs " -l$<TARGET_FILE_BASE_NAME:${t}>")
    string(APPEND install_libs " -l$<TARGET_FILE_BASE_NAME:${t}>")
  endforeach()
  set(build_cflags "-I${PC_INCLUDE_DIR}")
  foreach(d IN LISTS PC_BUILD_INCLUDES)
    string(APPEND build_cflags " -I${d}")
  endforeach()
  set(install_cflags "-I\${includedir}")
  foreach(d IN LISTS PC_INSTALL_INCLUDES)
    string(APPEND install_cflags " -I\${includedir}/${d}")
  endforeach()
  # ${pcfiledir}/.. per component of <libdir>/pkgconfig leads back to the prefix.
  string(REPLACE "/" ";" parts "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
  set(up "\${pcfiledir}")
  foreach(p IN LISTS parts)
    string(APPEND up "/..")
  endforeach()
  set(common "Name: ${PC_NAME}\nDescription: ${PC_DESCRIPTION}\nVersion: ${PC_VERSION}\n")
  if(PC_REQUIRES)
    string(APPEND common "Requires: ${PC_REQUIRES}\n")
  endif()
  file(GENERATE OUTPUT ${PC_BUILD_DIR}/${PC_NAME}.pc CONTENT
    "${common}Libs:${build_libs} ${PC_SYSTEM_LIBS}\nCflags: ${build_cflags}\n")
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/install/${PC_NAME}.pc CONTENT
    "prefix=${up}\nlibdir=\${prefix}/${CMAKE_INSTALL_LIBDIR}\nincludedir=\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}\n${common}Libs: ${install_libs} ${PC_SYSTEM_LIBS}\nCflags: ${install_cflags}\n")
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/install/${PC_NAME}.pc
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endfunction()
