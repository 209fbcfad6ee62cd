# propopt_studies: what is computed with the coupled analysis, one folder a kind of study:
#   paper/     the reproduction of the paper (variants, calibration, comparison, report, sensitivity,
#              identifiability, significance)
#   sweep/     sweeps of the coupled analysis and of bem alone, the objective's landscape
#   optimize/  the ply-angle optimization of a case, its objective, constraints and outputs
#   plate/     the plate case of `propopt plate` (static and modal)
#   search/    `propopt study search`, the hypotheses' product scored on what it was not fitted to
propopt_library(propopt_studies
  SOURCES
    src/optimize/constrained_study.cpp
    src/optimize/constrained_study_output.cpp
    src/optimize/design_evaluation.cpp
    src/optimize/evaluation_memo.cpp
    src/optimize/optimize.cpp
    src/optimize/optimize_analysis.cpp
    src/optimize/optimize_case.cpp
    src/optimize/optimize_objective.cpp
    src/optimize/optimize_observer.cpp
    src/optimize/optimize_output.cpp
    src/optimize/optimize_result.cpp
    src/optimize/optimize_setup.cpp
    src/paper/calibration.cpp
    src/paper/calibration_fit.cpp
    src/paper/comparison.cpp
    src/paper/figure5_band.cpp
    src/paper/hypotheses.cpp
    src/paper/identifiability.cpp
    src/paper/identifiability_probe.cpp
    src/paper/report_md.cpp
    src/paper/report_sensitivity.cpp
    src/paper/reproduce.cpp
    src/paper/reproduce_write.cpp
    src/paper/sensitivity.cpp
    src/paper/significance.cpp
    src/paper/variant_score.cpp
    src/paper/variants.cpp
    src/plate/plate_case.cpp
    src/plate/plate_modes.cpp
    src/search/search.cpp
    src/search/search_journal.cpp
    src/search/search_null.cpp
    src/search/search_reuse.cpp
    src/search/search_run.cpp
    src/search/search_scores.cpp
    src/search/search_select.cpp
    src/search/search_space.cpp
    src/search/search_write.cpp
    src/sweep/bem_sweep.cpp
    src/sweep/landscape.cpp
    src/sweep/sweep.cpp
  PUBLIC propopt_case_formats propopt_coupling propopt_runtime propopt_plot conmin::conmin
  PRIVATE Threads::Threads)
