# Legacy Fortran programs of our own (fixed form, COMMON /CNMN1/, the IGOTO loop) linked against
# libconmin_fortran, and a program using the conmin_bindings module: their printed output is
# compared line for line with the legacy printouts and call traces of reference/conmin-legacy
# (label legacy). Without gfortran (or python3) one test reports itself skipped.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(NOT CMAKE_Fortran_COMPILER OR NOT TARGET conmin_fortran OR NOT Python3_Interpreter_FOUND)
  add_test(NAME fortran_drivers_skipped
    COMMAND ${CMAKE_COMMAND} -E echo "no gfortran or python3: the Fortran tests are skipped")
  set_tests_properties(fortran_drivers_skipped PROPERTIES LABELS legacy
    PASS_REGULAR_EXPRESSION "^$" SKIP_REGULAR_EXPRESSION "skipped")
  return()
endif()

set(REF ${PROJECT_SOURCE_DIR}/reference/conmin-legacy)
set(COMPARE ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_legacy_run.py)

# propopt_fortran_driver(<program> <sources...>)
function(propopt_fortran_driver name)
  add_executable(f77_${name} ${ARGN} legacy_trace.f)
  target_compile_options(f77_${name} PRIVATE -std=legacy)
  target_link_libraries(f77_${name} PRIVATE conmin::conmin_fortran)
endfunction()

# propopt_fortran_case(<program> <case folder> <IPRINT> <printout file>)
function(propopt_fortran_case program case iprint printout)
  set(input "${iprint}")
  if(program STREQUAL "manual_ex3")
    set(input "${iprint} 0")  # IPRINT and NSCAL
  endif()
  add_test(NAME fortran_legacy_${program}_iprint${iprint}
    COMMAND ${COMPARE} --stdin "${input}" --printout ${REF}/${case}/${printout}
      --calls ${REF}/${case}/calls.csv -- $<TARGET_FILE:f77_${program}>)
  set_tests_properties(fortran_legacy_${program}_iprint${iprint} PROPERTIES LABELS legacy)
endfunction()

propopt_fortran_driver(manual_ex1 manual_ex1.f rosen_suzuki.f)
propopt_fortran_driver(manual_ex2 manual_ex2.f rosen_suzuki.f)
propopt_fortran_driver(manual_ex3 manual_ex3.f)
propopt_fortran_driver(tp37 tp37.f)
propopt_fortran_driver(hs21 hs21.f)
propopt_fortran_driver(rosenbrock2d rosenbrock2d.f)

propopt_fortran_case(manual_ex1 manual_ex1_rosen_suzuki_fd 5 legacy-output.txt)
propopt_fortran_case(manual_ex1 manual_ex1_rosen_suzuki_fd 2 legacy-output-manual-iprint2.txt)
propopt_fortran_case(manual_ex2 manual_ex2_rosen_suzuki_analytic 5 legacy-output.txt)
propopt_fortran_case(manual_ex2 manual_ex2_rosen_suzuki_analytic 1 legacy-output-manual-iprint1.txt)
propopt_fortran_case(manual_ex3 manual_ex3_three_bar_truss 5 legacy-output.txt)
propopt_fortran_case(manual_ex3 manual_ex3_three_bar_truss 1 legacy-output-manual-iprint1.txt)
propopt_fortran_case(tp37 tp37 5 legacy-output.txt)
propopt_fortran_case(hs21 hs21_analytic 5 legacy-output.txt)
propopt_fortran_case(rosenbrock2d unc_rosenbrock2d_analytic 5 legacy-output.txt)

# IPRINT = 0: nothing printed, the same requests.
add_test(NAME fortran_legacy_manual_ex2_iprint0
  COMMAND ${COMPARE} --stdin "0" --printout ${CMAKE_CURRENT_SOURCE_DIR}/empty.txt
    --calls ${REF}/manual_ex2_rosen_suzuki_analytic/calls.csv -- $<TARGET_FILE:f77_manual_ex2>)
set_tests_properties(fortran_legacy_manual_ex2_iprint0 PROPERTIES LABELS legacy)

# Bad input: IPRINT = 7 stops the program with STOP 2 and a message naming IPRINT.
add_test(NAME fortran_legacy_bad_iprint
  COMMAND ${COMPARE} --stdin "7" --expect-exit 2
    "--expect-text=IPRINT (COMMON /CNMN1/) must be in 0..5, got 7" -- $<TARGET_FILE:f77_manual_ex2>)
set_tests_properties(fortran_legacy_bad_iprint PROPERTIES LABELS legacy)

# Scaling (NSCAL = 2) has no legacy reference run: the legacy driver on libconmin_fortran must
# print and request exactly what `propopt conmin` does on the same problem (the C++ Solver), which
# checks the X/C(1..NDV) hand-over of scaled variables.
add_test(NAME fortran_scaled_port_run
  COMMAND propopt conmin ${CMAKE_CURRENT_SOURCE_DIR}/truss_scaled.json
    --out ${CMAKE_CURRENT_BINARY_DIR}/truss_scaled --iprint 5)
set_tests_properties(fortran_scaled_port_run PROPERTIES FIXTURES_SETUP truss_scaled LABELS legacy)
add_test(NAME fortran_legacy_manual_ex3_nscal2
  COMMAND ${COMPARE} --stdin "5 2" --printout ${CMAKE_CURRENT_BINARY_DIR}/truss_scaled/report.txt
    --calls ${CMAKE_CURRENT_BINARY_DIR}/truss_scaled/trace.csv -- $<TARGET_FILE:f77_manual_ex3>)
set_tests_properties(fortran_legacy_manual_ex3_nscal2 PROPERTIES FIXTURES_REQUIRED truss_scaled
  LABELS legacy)

# New Fortran code: the conmin_bindings module (ISO_C_BINDING over the C interface).
add_executable(f90_bindings_rosen_suzuki bindings_rosen_suzuki.f90 rosen_suzuki.f legacy_trace.f)
set_source_files_properties(rosen_suzuki.f legacy_trace.f PROPERTIES COMPILE_OPTIONS -std=legacy)
target_link_libraries(f90_bindings_rosen_suzuki PRIVATE conmin::conmin_fortran)
add_test(NAME fortran_bindings_manual_ex2
  COMMAND ${COMPARE} --printout ${REF}/manual_ex2_rosen_suzuki_analytic/legacy-output.txt
    --calls ${REF}/manual_ex2_rosen_suzuki_analytic/calls.csv
    -- $<TARGET_FILE:f90_bindings_rosen_suzuki>)
set_tests_properties(fortran_bindings_manual_ex2 PROPERTIES LABELS unit)

# The module with arrays longer and shorter than NDV and NCON (x(9), x(2000000), x(1), g(0)), and
# the names it shares with the C interface.
add_executable(f90_bindings_array_sizes bindings_array_sizes.f90)
target_link_libraries(f90_bindings_array_sizes PRIVATE conmin::conmin_fortran)
add_test(NAME fortran_bindings_array_sizes COMMAND f90_bindings_array_sizes)
add_test(NAME fortran_bindings_short_array_stops COMMAND f90_bindings_array_sizes short)
set_tests_properties(fortran_bindings_array_sizes PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "all array-size checks passed")
set_tests_properties(fortran_bindings_short_array_stops PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "conmin_x: x has 1 elements, fewer than NDV = 2")
# The module's source is standard Fortran 2003 and needs only the C library: built here from
# conmin/fortran/conmin_bindings.f90 with -std=f2003, as a user of another compiler builds the
# installed copy (conmin/README.md), and linked against conmin::conmin alone.
add_executable(f2003_bindings_array_sizes ${PROJECT_SOURCE_DIR}/conmin/fortran/conmin_bindings.f90
  bindings_array_sizes.f90)
set_source_files_properties(${PROJECT_SOURCE_DIR}/conmin/fortran/conmin_bindings.f90 TARGET_DIRECTORY
  f2003_bindings_array_sizes PROPERTIES COMPILE_OPTIONS "-std=f2003;-Wall;-Werror")
set_target_properties(f2003_bindings_array_sizes PROPERTIES
  Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/f2003_modules)
target_link_libraries(f2003_bindings_array_sizes PRIVATE conmin::conmin)
add_test(NAME fortran_bindings_f2003_source COMMAND f2003_bindings_array_sizes)
set_tests_properties(fortran_bindings_f2003_source PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "all array-size checks passed")
