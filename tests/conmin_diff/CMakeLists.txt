# The printout/trace comparison library (unit) and the `propopt conmin-diff` command.
propopt_add_test(conmin_diff_tests LABELS unit SOURCES conmin_diff_test.cpp conmin_diff_self_test.cpp
  conmin_diff_damage_test.cpp conmin_diff_cli_test.cpp
  LIBS conmin_diff cli_runner)
add_dependencies(conmin_diff_tests propopt)
# The fuzz target's seed corpus (tests/fuzz/seed_corpora.cmake), for the self-comparison test.
set(corpus ${CMAKE_CURRENT_BINARY_DIR}/seed_corpus)
add_custom_target(conmin_diff_seed_corpus ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DDEST=${corpus}
          -P ${PROJECT_SOURCE_DIR}/tests/fuzz/seed_corpora.cmake
  COMMENT "Seed corpus of the conmin_diff fuzz target")
add_dependencies(conmin_diff_tests conmin_diff_seed_corpus)
target_compile_definitions(conmin_diff_tests PRIVATE CONMIN_DIFF_CORPUS="${corpus}/conmin_diff")
