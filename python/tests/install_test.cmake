# python.installed_package: `cmake --install` of the whole project into a staging root below the
# build tree (DESTDIR=WORK/root, the configured prefix unchanged, so the layout is the real
# install's: <root>/usr/local/lib/python3.11/dist-packages/propopt, <root>/usr/local/share/propopt
# on Debian 12), then the installed package alone (PYTHONPATH = its site-packages folder, run from
# WORK) with PYTHON: CHECK (installed_package.py). Arguments (-D before -P): BUILD_DIR, WORK,
# PYTHON, CHECK, PREFIX (CMAKE_INSTALL_PREFIX), PACKAGE_DIR (the configured install folder of the
# package) and SITE_PACKAGES (the interpreter's).
function(run)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out
    ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    list(JOIN ARGN " " cmd)
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

set(root ${WORK}/root)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
run(${CMAKE_COMMAND} -E env DESTDIR=${root} ${CMAKE_COMMAND} --install ${BUILD_DIR})
run(${CMAKE_COMMAND} -E env --unset=PROPOPT_REFERENCE_DIR --unset=PYTHONHOME
  PYTHONPATH=${root}${PACKAGE_DIR} PYTHONDONTWRITEBYTECODE=1 PYTHONNOUSERSITE=1
  ${PYTHON} ${CHECK} ${root} ${PREFIX} ${PACKAGE_DIR} ${SITE_PACKAGES})
