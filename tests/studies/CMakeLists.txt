# The reproduction as a study: the ply-order hypothesis against laminates written out in
# full, the flat-objective rule, the variants' fit targets and scores, identifiability.
propopt_add_test(study_tests LABELS unit
  SOURCES ply_order_test.cpp significance_test.cpp figure5_band_test.cpp variants_test.cpp identifiability_test.cpp case_hypotheses_test.cpp
          sweep_figures_test.cpp
          design_constraints_test.cpp
          written_case_test.cpp reproduce_concurrency_test.cpp report_sensitivity_test.cpp
          plate_case_test.cpp evaluation_memo_test.cpp search_test.cpp
  LIBS propopt_studies)

# `propopt study sensitivity` through the executable: bad input, and one setting's CSV rows.
propopt_add_test(study_cli_tests LABELS paper SOURCES study_cli_test.cpp LIBS cli_runner nlohmann_json::nlohmann_json)
add_dependencies(study_cli_tests propopt)

# `propopt study search` through the executable: bad SPACE.json, a search killed and resumed.
propopt_add_test(search_cli_tests LABELS unit SOURCES search_cli_test.cpp LIBS cli_runner nlohmann_json::nlohmann_json)
add_dependencies(search_cli_tests propopt)

# The same search at mpirun -np 1 and -np 2 writes the same bytes (skipped without MPI). Not in
# the sanitizer build: OpenMPI's own start-up allocations are reported by LeakSanitizer.
if(PROPOPT_MPI_FOUND AND PROPOPT_MPIEXEC AND NOT PROPOPT_SANITIZE)
  add_test(NAME StudySearchMpi.OneAndTwoRanksWriteTheSameBytes
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/search_mpi_test.sh ${PROPOPT_MPIEXEC} $<TARGET_FILE:propopt>
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(StudySearchMpi.OneAndTwoRanksWriteTheSameBytes PROPERTIES LABELS "unit;mpi"
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
else()
  message(STATUS "propopt: no MPI (or a sanitizer build), the study search MPI test is not added")
endif()
