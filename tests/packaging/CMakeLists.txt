# Packaging (label unit): tiny projects of "another user" consume conmin from the build tree,
# from an install tree (cmake --install of conmin/), through add_subdirectory(conmin), and, for a
# legacy Fortran program and a C program, through pkg-config (conmin-fortran.pc, conmin.pc); and
# fem and bem from their install tree, through find_package and pkg-config (fem.pc, bem.pc).
# Not in a sanitizer build: the consumers are plain builds, and an ASan-instrumented libconmin.a
# does not link into them (they test the packages, which the Release stage of .ci/run covers).
if(PROPOPT_SANITIZE)
  message(STATUS "Packaging tests not registered: PROPOPT_SANITIZE is ON")
  return()
endif()
set(script ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set(work ${CMAKE_CURRENT_BINARY_DIR})
set(prefix ${work}/install)
set(launcher "")
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(launcher "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
endif()

add_test(NAME packaging_install
  COMMAND ${CMAKE_COMMAND} -DMODE=install -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${prefix} -P ${script})
set_tests_properties(packaging_install PROPERTIES FIXTURES_SETUP conmin_installed)

add_test(NAME packaging_cxx_build_tree
  COMMAND ${CMAKE_COMMAND} -DMODE=cmake -DPROJECT=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK=${work}/cxx-build-tree "-DARGS=-Dconmin_DIR=${PROJECT_BINARY_DIR}/conmin ${launcher}" -P ${script})
add_test(NAME packaging_cxx_install_tree
  COMMAND ${CMAKE_COMMAND} -DMODE=cmake -DPROJECT=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK=${work}/cxx-install-tree "-DARGS=-DCMAKE_PREFIX_PATH=${prefix} ${launcher}" -P ${script})
set_tests_properties(packaging_cxx_install_tree PROPERTIES FIXTURES_REQUIRED conmin_installed)
add_test(NAME packaging_cxx_add_subdirectory
  COMMAND ${CMAKE_COMMAND} -DMODE=cmake -DPROJECT=${CMAKE_CURRENT_SOURCE_DIR}/subdir_consumer
    -DWORK=${work}/cxx-subdir "-DARGS=-DCONMIN_SOURCE_DIR=${PROJECT_SOURCE_DIR}/conmin ${launcher}" -P ${script})
set(check_paths OFF)
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT PROPOPT_SANITIZE)
  set(check_paths ON)
endif()
# The whole project installed: propopt runs from the install tree with its reference data.
add_test(NAME packaging_propopt_install
  COMMAND ${CMAKE_COMMAND} -DMODE=propopt -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DPREFIX=${work}/propopt-install -DWORK=${work}/propopt-run -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DCHECK_PATHS=${check_paths} -P ${script})
# python.installed_package installs the same build tree (one install_manifest.txt): not at once.
set_tests_properties(packaging_propopt_install PROPERTIES RESOURCE_LOCK build_tree_install)
set(packaging_tests packaging_propopt_install packaging_install packaging_cxx_build_tree packaging_cxx_install_tree
  packaging_cxx_add_subdirectory)

# fem and bem installed alone into their own prefix (cmake --install of fem/ and bem/), then a
# program of another project on each through find_package (below, and through pkg-config).
set(fem_bem_prefix ${work}/install-fem-bem)
add_test(NAME packaging_fem_bem_install
  COMMAND ${CMAKE_COMMAND} -DMODE=install -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${fem_bem_prefix}
    -DDIRS=fem,bem -P ${script})
set_tests_properties(packaging_fem_bem_install PROPERTIES FIXTURES_SETUP fem_bem_installed)
list(APPEND packaging_tests packaging_fem_bem_install)
foreach(lib fem bem)
  add_test(NAME packaging_${lib}_install_tree
    COMMAND ${CMAKE_COMMAND} -DMODE=cmake -DPROJECT=${CMAKE_CURRENT_SOURCE_DIR}/${lib}_consumer
      -DWORK=${work}/${lib}-install-tree "-DARGS=-DCMAKE_PREFIX_PATH=${fem_bem_prefix} ${launcher}" -P ${script})
  set_tests_properties(packaging_${lib}_install_tree PROPERTIES FIXTURES_REQUIRED fem_bem_installed)
  list(APPEND packaging_tests packaging_${lib}_install_tree)
endforeach()

find_program(PKG_CONFIG_EXECUTABLE pkg-config)
find_package(Python3 COMPONENTS Interpreter QUIET)
# tests/c_api enables C in its own folder's scope only; check_language caches the compiler, so the
# C consumer below gets it however the build folder was configured (a fresh one gave it empty).
include(CheckLanguage)
check_language(C)
if(PKG_CONFIG_EXECUTABLE AND CMAKE_C_COMPILER)
  set(c_test ${PROJECT_SOURCE_DIR}/tests/c_api/c_api_test.c)
  add_test(NAME packaging_c_pkgconfig_install_tree
    COMMAND ${CMAKE_COMMAND} -DMODE=pkgconfig -DPACKAGE=conmin -DPC_PATH=${prefix}/${CMAKE_INSTALL_LIBDIR}/pkgconfig
      -DCOMPILER=${CMAKE_C_COMPILER} -DSOURCES=${c_test} -DWORK=${work}/c-pkgconfig -P ${script})
  set_tests_properties(packaging_c_pkgconfig_install_tree PROPERTIES FIXTURES_REQUIRED conmin_installed)
  list(APPEND packaging_tests packaging_c_pkgconfig_install_tree)
endif()
if(PKG_CONFIG_EXECUTABLE)
  # fem.pc (which requires eigen3.pc) and bem.pc: the same consumers, compiled without CMake.
  foreach(lib fem bem)
    add_test(NAME packaging_${lib}_pkgconfig_install_tree
      COMMAND ${CMAKE_COMMAND} -DMODE=pkgconfig -DPACKAGE=${lib} -DPC_PATH=${fem_bem_prefix}/${CMAKE_INSTALL_LIBDIR}/pkgconfig
        "-DCOMPILER=${CMAKE_CXX_COMPILER} -std=c++20" -DSOURCES=${CMAKE_CURRENT_SOURCE_DIR}/${lib}_consumer/main.cpp
        -DWORK=${work}/${lib}-pkgconfig -P ${script})
    set_tests_properties(packaging_${lib}_pkgconfig_install_tree PROPERTIES FIXTURES_REQUIRED fem_bem_installed)
    list(APPEND packaging_tests packaging_${lib}_pkgconfig_install_tree)
  endforeach()
endif()
if(PKG_CONFIG_EXECUTABLE AND CMAKE_Fortran_COMPILER AND TARGET conmin_fortran AND Python3_Interpreter_FOUND)
  # An unmodified legacy program linked the way the README shows:
  #   gfortran -std=legacy driver.f $(pkg-config --libs conmin-fortran) -o driver
  set(f ${PROJECT_SOURCE_DIR}/tests/fortran)
  set(ref ${PROJECT_SOURCE_DIR}/reference/conmin-legacy/manual_ex3_three_bar_truss)
  set(compare "${Python3_EXECUTABLE} ${f}/compare_legacy_run.py --stdin 5,0 --printout ${ref}/legacy-output.txt --calls ${ref}/calls.csv")
  foreach(tree build install)
    if(tree STREQUAL "build")
      set(pc ${PROJECT_BINARY_DIR}/conmin/pkgconfig)
    else()
      set(pc ${prefix}/${CMAKE_INSTALL_LIBDIR}/pkgconfig)
    endif()
    add_test(NAME packaging_fortran_pkgconfig_${tree}_tree
      COMMAND ${CMAKE_COMMAND} -DMODE=pkgconfig -DPACKAGE=conmin-fortran -DPC_PATH=${pc}
        "-DCOMPILER=${CMAKE_Fortran_COMPILER} -std=legacy"
        "-DSOURCES=${f}/manual_ex3.f ${f}/legacy_trace.f" -DWORK=${work}/fortran-${tree}
        "-DCOMPARE=${compare}" -P ${script})
    list(APPEND packaging_tests packaging_fortran_pkgconfig_${tree}_tree)
  endforeach()
  set_tests_properties(packaging_fortran_pkgconfig_install_tree PROPERTIES FIXTURES_REQUIRED conmin_installed)
endif()

# Projects without C++ (LANGUAGES Fortran, C, Fortran C), each with find_package on the install
# tree and with add_subdirectory(conmin); the targets bring the C++ runtime and Threads.
check_language(Fortran)
set(language_sets "")
if(CMAKE_C_COMPILER)
  list(APPEND language_sets C)
endif()
if(CMAKE_Fortran_COMPILER AND TARGET conmin_fortran)
  list(APPEND language_sets Fortran)
  if(CMAKE_C_COMPILER)
    list(APPEND language_sets Fortran,C)
  endif()
endif()
set(other ${CMAKE_CURRENT_SOURCE_DIR}/other_languages)
foreach(languages IN LISTS language_sets)
  string(TOLOWER "${languages}" name)
  string(REPLACE "," "_" name "${name}")
  set(common "-DLANGUAGES=${languages} -DTESTS_DIR=${PROJECT_SOURCE_DIR}/tests")
  add_test(NAME packaging_${name}_find_package
    COMMAND ${CMAKE_COMMAND} -DMODE=cmake -DPROJECT=${other} -DWORK=${work}/${name}-install-tree
      "-DARGS=${common} -DCMAKE_PREFIX_PATH=${prefix}" -P ${script})
  set_tests_properties(packaging_${name}_find_package PROPERTIES FIXTURES_REQUIRED conmin_installed)
  add_test(NAME packaging_${name}_add_subdirectory
    COMMAND ${CMAKE_COMMAND} -DMODE=cmake -DPROJECT=${other} -DWORK=${work}/${name}-subdir
      "-DARGS=${common} -DCONMIN_SOURCE_DIR=${PROJECT_SOURCE_DIR}/conmin ${launcher}" -P ${script})
  list(APPEND packaging_tests packaging_${name}_find_package packaging_${name}_add_subdirectory)
endforeach()

# BUILD_SHARED_LIBS=ON: libconmin.so.<version> with the soname libconmin.so.<major> (and
# libconmin_fortran), no archive, and a consumer (the last language set) that loads them.
list(GET language_sets -1 shared_languages)
get_target_property(conmin_version conmin VERSION)
get_target_property(conmin_soversion conmin SOVERSION)
add_test(NAME packaging_shared_libraries
  COMMAND ${CMAKE_COMMAND} -DMODE=shared -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPROJECT=${other}
    -DWORK=${work}/shared -DVERSION=${conmin_version} -DSOVERSION=${conmin_soversion}
    "-DARGS=-DLANGUAGES=${shared_languages} -DTESTS_DIR=${PROJECT_SOURCE_DIR}/tests ${launcher}" -P ${script})
set_tests_properties(packaging_shared_libraries PROPERTIES PROCESSORS 2)
list(APPEND packaging_tests packaging_shared_libraries)

# No installed file holds the source or build tree's path (-ffile-prefix-map, and gfortran's
# sources given as relative paths: conmin/cmake/other_languages.cmake). Release builds only:
# debug information and sanitizers record paths by design.
if(check_paths)
  add_test(NAME packaging_no_build_paths_installed
    COMMAND ${CMAKE_COMMAND} -DMODE=paths -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DWORK=${work}/paths -P ${script})
  set_tests_properties(packaging_no_build_paths_installed PROPERTIES RESOURCE_LOCK build_tree_install)
  list(APPEND packaging_tests packaging_no_build_paths_installed)
endif()
set_tests_properties(${packaging_tests} PROPERTIES LABELS unit)

# The umbrella headers include every public header of their library.
foreach(lib conmin fem bem)
  add_test(NAME umbrella_header_${lib}
    COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/${lib}/include/${lib}
      -DUMBRELLA=${lib}.hpp -DPREFIX=${lib} -P ${CMAKE_CURRENT_SOURCE_DIR}/umbrella_headers.cmake)
  set_tests_properties(umbrella_header_${lib} PROPERTIES LABELS unit)
endforeach()
