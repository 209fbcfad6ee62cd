# The libFuzzer targets of the project's readers, one per input format (docs/fuzzing.md).
# Two uses of this file:
#   - in the clang tree that scripts/fuzz.sh configures (PROPOPT_FUZZ=ON): the harnesses
#     fuzz_<target> and their seed corpora (<tree>/corpus/<target>);
#   - in the ordinary build (GCC, PROPOPT_FUZZ=OFF, not under PROPOPT_SANITIZE): CTest tests that
#     build that clang tree (fuzz_build, which also shows that every library and the propopt
#     executable compile with clang without a warning) and run each target for a short fixed
#     number of executions (fuzz_<target>), all labelled `fuzz` and skipped without clang.
set(PROPOPT_FUZZ_TARGETS conmin_problem conmin_expression plate_case bem_case case_file csv laminate range
  conmin_diff gnuplot_string)

if(PROPOPT_FUZZ)
  add_library(propopt_fuzz_support STATIC fuzz_support.cpp)
  target_include_directories(propopt_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(propopt_fuzz_support PRIVATE ${PROPOPT_WARNINGS})
  target_compile_definitions(propopt_fuzz_support PRIVATE PROPOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(propopt_fuzz_support PUBLIC propopt_coupling)

  # What each harness links besides the support library.
  set(libs_conmin_problem conmin_lab)
  set(libs_conmin_expression conmin_lab)
  set(libs_plate_case propopt_studies)
  set(libs_bem_case propopt_case_formats)
  set(libs_case_file propopt_studies)
  set(libs_csv propopt_case_formats)
  set(libs_laminate propopt_coupling)
  set(libs_range propopt_studies propopt_cli)
  set(libs_conmin_diff conmin_diff)
  set(libs_gnuplot_string propopt_plot)
  foreach(t IN LISTS PROPOPT_FUZZ_TARGETS)
    add_executable(fuzz_${t} ${t}_fuzz.cpp)
    target_compile_options(fuzz_${t} PRIVATE ${PROPOPT_WARNINGS} -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${t} PRIVATE ${libs_${t}})
    if(NOT t STREQUAL "conmin_diff")
      target_link_libraries(fuzz_${t} PRIVATE propopt_fuzz_support)
    endif()
  endforeach()

  add_custom_target(fuzz_corpora ALL
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DDEST=${PROJECT_BINARY_DIR}/corpus
            -P ${CMAKE_CURRENT_SOURCE_DIR}/seed_corpora.cmake
    COMMENT "Seed corpora of the fuzz targets from reference/ and examples/")
  return()
endif()

if(PROPOPT_SANITIZE)
  return()  # the fuzz tree has its own sanitizers; the sanitizer build need not build it again
endif()

set(fuzz_script ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh)
set(fuzz_tree ${PROJECT_BINARY_DIR}/fuzz)
# The clang tree is configured and built once (ccache makes a rebuild cheap); 77 = no clang or no
# libFuzzer runtime, so the test and every target's test report themselves skipped.
add_test(NAME fuzz_build COMMAND ${fuzz_script} --tree ${fuzz_tree} --build-only)
set_tests_properties(fuzz_build PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_tree SKIP_RETURN_CODE 77
  TIMEOUT 3600 PROCESSORS 2)
# Each target over its seed corpus (and tests/fuzz/regressions/<target>) for 2000 executions from
# a fixed seed: any crash, sanitizer report, uncaught exception or timeout fails the test.
foreach(t IN LISTS PROPOPT_FUZZ_TARGETS)
  add_test(NAME fuzz_${t} COMMAND ${fuzz_script} --tree ${fuzz_tree} --no-build --runs 2000 --seed 1 ${t})
  set_tests_properties(fuzz_${t} PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzz_tree SKIP_RETURN_CODE 77
    TIMEOUT 300)
endforeach()
