# Packaging (label unit): tiny projects of "another user" consume conmin from the build tree,
# from an install tree (cmake --install of conmin/), through add_subdirectory(conmin), and, for a
# legacy Fortran program and a C program, through pkg-config (conmin-fortran.pc, conmin.pc).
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
set_tests_properties(${packaging_tests} PROPERTIES LABELS unit)

# The umbrella headers include every public header of their library.
foreach(lib conmin fem)
  add_test(NAME umbrella_header_${lib}
    COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/${lib}/include/${lib}
      -DUMBRELLA=${lib}.hpp -DPREFIX=${lib} -P ${CMAKE_CURRENT_SOURCE_DIR}/umbrella_headers.cmake)
  set_tests_properties(umbrella_header_${lib} PROPERTIES LABELS unit)
endforeach()
