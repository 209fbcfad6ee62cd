# The pytest suites of the Python package, one CTest test per file, run by Debian's interpreter
# with the package from the build tree and nothing else set up (PYTHONPATH only, the README's one
# variable: PROPOPT_REFERENCE_DIR and PROPOPT_DEFAULT_CASE are unset, the package finds the
# reference data itself) and the C++ command-line tool for comparisons.
# A pytest run fails the CTest test by its exit code (pytest exits 5 when no test ran); a skipped
# test fails it too (FAIL_REGULAR_EXPRESSION), so a missing dependency cannot pass silently.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, scipy, pytest, matplotlib"
  RESULT_VARIABLE propopt_python_test_modules ERROR_QUIET)
if(NOT propopt_python_test_modules EQUAL 0)
  message(STATUS "Python package tests not registered: ${Python3_EXECUTABLE} lacks numpy, scipy, "
                 "pytest or matplotlib (python3-numpy python3-scipy python3-pytest python3-matplotlib)")
  return()
endif()

file(GLOB PROPOPT_PYTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${PROPOPT_PYTESTS})
  get_filename_component(name ${test_file} NAME_WE)
  # test_legacy_*.py replay the legacy CONMIN reference cases; the rest are unit tests.
  set(label unit)
  if(name MATCHES "^test_legacy")
    set(label legacy)
  endif()
  add_test(NAME python.${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -p no:cacheprovider -q -rs ${test_file}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES LABELS "${label};python"
    FAIL_REGULAR_EXPRESSION "[0-9]+ skipped|no tests ran|[0-9]+ deselected|[0-9]+ xfailed"
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;PROPOPT_BINARY=$<TARGET_FILE:propopt>;PROPOPT_PYTHON_PACKAGE=${PROJECT_BINARY_DIR}/python/propopt"
    ENVIRONMENT_MODIFICATION "PROPOPT_REFERENCE_DIR=unset:;PROPOPT_DEFAULT_CASE=unset:")
endforeach()

# The installed package (label unit): `cmake --install` of the whole project into a staging root
# below the build tree (DESTDIR), then the installed package alone with Debian's interpreter
# (install_test.cmake, installed_package.py). Not under PROPOPT_SANITIZE: this folder is not
# entered then (an ASan extension does not load into a plain interpreter, python/CMakeLists.txt).
add_test(NAME python.installed_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/installed
    -DPYTHON=${Python3_EXECUTABLE} -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/installed_package.py
    -DPREFIX=${CMAKE_INSTALL_PREFIX} -DPACKAGE_DIR=${PROPOPT_PYTHON_INSTALL_FULLDIR}
    -DSITE_PACKAGES=${propopt_platlib} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
# The same `cmake --install` of the build tree as packaging_propopt_install (one install_manifest.txt).
set_tests_properties(python.installed_package PROPERTIES LABELS "unit;python" RESOURCE_LOCK build_tree_install)
