# conmin_lab: the CONMIN problem-file toolkit of `propopt conmin` and of the Python module's CONMIN
# part: problem files with muparser expressions, the run of a problem, the verdict on its final
# point, the narration (explain), the history, the pictures and the gradient check. It links conmin
# and the io libraries for files, processes and plots; nothing of the propeller.
propopt_library(conmin_lab
  SOURCES
    src/explain.cpp
    src/gradient_check.cpp
    src/history.cpp
    src/outputs.cpp
    src/pictures.cpp
    src/problem.cpp
    src/problem_expression.cpp
    src/problem_run.cpp
    src/verdict.cpp
  PUBLIC conmin::conmin propopt_formats propopt_runtime propopt_plot propopt_base
  PRIVATE ${MUPARSER_LIBRARY})
target_include_directories(conmin_lab PRIVATE ${MUPARSER_INCLUDE_DIR})
