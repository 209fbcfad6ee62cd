# The Python package `propopt` (pybind11 extension `propopt._core` plus the pure-Python modules in
# python/propopt/). Built for Debian's /usr/bin/python3 unless -DPython3_EXECUTABLE=... says
# otherwise; another python3 may come first on PATH, so it is named explicitly.
#
# Usable from the build tree with PYTHONPATH=<build>/python, or installed by `cmake --install` into
# the interpreter's site-packages (PROPOPT_PYTHON_INSTALL_DIR).
#
# Skipped (with a message, no tests registered) when pybind11 or the Python headers are missing,
# and under PROPOPT_SANITIZE: an ASan-instrumented extension only imports into an interpreter
# started with LD_PRELOAD=libasan.so, which the sanitizer CI stage does not do.

if(PROPOPT_SANITIZE)
  message(STATUS "Python package not built: PROPOPT_SANITIZE is ON (an ASan extension module needs "
                 "LD_PRELOAD of libasan to import)")
  return()
endif()

if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the propopt package")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(STATUS "Python package not built: no Python 3 interpreter with its headers "
                 "(python3-dev) at ${Python3_EXECUTABLE}")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)  # use the Python3 found above, not the first python3 on PATH
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "Python package not built: pybind11 not found (Debian package pybind11-dev)")
  return()
endif()
message(STATUS "Python package propopt: for ${Python3_EXECUTABLE} (${Python3_VERSION})")

# The extension links the static project libraries into a shared object: they are compiled as
# position-independent code (which changes no arithmetic: -ffp-contract=off stays). It is built in
# two parts, each compiled against only what it may use: the CONMIN part (minimize, the verdict)
# links conmin_lab, the CONMIN problem toolkit, and nothing of the propeller; the propeller part
# (the coupled analysis, load_case, the sweep) links coupling, the case files and the studies,
# never the command line.
set(PROPOPT_PYTHON_LINKED conmin fem bem propopt_base propopt_coupling propopt_formats
  propopt_runtime propopt_plot propopt_case_formats propopt_studies conmin_lab)
foreach(lib ${PROPOPT_PYTHON_LINKED})
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endforeach()

function(propopt_python_part name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} OBJECT ${P_SOURCES})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_compile_options(${name} PRIVATE ${PROPOPT_WARNINGS})
  target_link_libraries(${name} PRIVATE pybind11::module ${P_LIBS})
endfunction()
propopt_python_part(propopt_python_conmin SOURCES src/conmin_solver.cpp src/conmin_verdict.cpp
  LIBS conmin_lab)
propopt_python_part(propopt_python_propeller SOURCES src/coupled_analysis.cpp
  LIBS propopt_studies propopt_case_formats propopt_coupling)

# NO_EXTRAS: no link-time optimization (the libraries are not LTO objects) and no stripping.
pybind11_add_module(propopt_core MODULE NO_EXTRAS src/module.cpp)
set_target_properties(propopt_core PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/propopt)
target_compile_options(propopt_core PRIVATE ${PROPOPT_WARNINGS})
target_compile_definitions(propopt_core PRIVATE PROPOPT_VERSION="${PROJECT_VERSION}")
target_link_libraries(propopt_core PRIVATE propopt_python_conmin propopt_python_propeller conmin::conmin)

# The pure-Python part is copied next to the extension so that <build>/python is the package root.
file(GLOB PROPOPT_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/propopt/*.py)
set(PROPOPT_PY_COPIES)
foreach(src ${PROPOPT_PY_SOURCES})
  get_filename_component(name ${src} NAME)
  set(dst ${CMAKE_CURRENT_BINARY_DIR}/propopt/${name})
  add_custom_command(OUTPUT ${dst} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${dst}
    DEPENDS ${src} COMMENT "Python package: ${name}")
  list(APPEND PROPOPT_PY_COPIES ${dst})
endforeach()
add_custom_target(propopt_python ALL DEPENDS ${PROPOPT_PY_COPIES} propopt_core)

# `cmake --install` puts the package into the interpreter's own site-packages (Debian 12:
# /usr/local/lib/python3.11/dist-packages, where pip puts packages, on /usr/bin/python3's path), as
# a folder below the install prefix so that --prefix and DESTDIR move it: the default prefix
# /usr/local gives lib/python3.11/dist-packages. A prefix the site-packages is not below gets the
# same layout under it (the last three parts, <prefix>/lib/python3.11/dist-packages), which the
# interpreter finds with PYTHONPATH. A PROPOPT_PYTHON_INSTALL_DIR given by hand (relative to the
# prefix, or absolute) is used as it is.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
  OUTPUT_VARIABLE propopt_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
set(PROPOPT_PYTHON_INSTALL_DIR "" CACHE STRING
  "Where cmake --install puts the propopt Python package (relative: below CMAKE_INSTALL_PREFIX; empty: the interpreter's site-packages)")
set(propopt_python_dir ${PROPOPT_PYTHON_INSTALL_DIR})
if(NOT propopt_python_dir)
  file(RELATIVE_PATH propopt_python_dir ${CMAKE_INSTALL_PREFIX} ${propopt_platlib})
  if(propopt_python_dir MATCHES "^\\.\\.")
    get_filename_component(packages ${propopt_platlib} NAME)
    get_filename_component(up ${propopt_platlib} DIRECTORY)
    get_filename_component(version ${up} NAME)
    get_filename_component(up ${up} DIRECTORY)
    get_filename_component(lib ${up} NAME)
    set(propopt_python_dir ${lib}/${version}/${packages})
  endif()
endif()
if(IS_ABSOLUTE ${propopt_python_dir})
  set(PROPOPT_PYTHON_INSTALL_FULLDIR ${propopt_python_dir})
else()
  set(PROPOPT_PYTHON_INSTALL_FULLDIR ${CMAKE_INSTALL_PREFIX}/${propopt_python_dir})
endif()
message(STATUS "Python package propopt: cmake --install puts it into ${PROPOPT_PYTHON_INSTALL_FULLDIR}")
install(TARGETS propopt_core LIBRARY DESTINATION ${propopt_python_dir}/propopt COMPONENT python)
install(FILES ${PROPOPT_PY_SOURCES} DESTINATION ${propopt_python_dir}/propopt COMPONENT python)

if(PROPOPT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
