# conmin_lab: the CONMIN problem-file toolkit of `propopt conmin` and of the Python module's CONMIN
# part: problem files with muparser expressions, the run of a problem, the verdict on its final
# point, the narration (explain), the history, the pictures and the gradient check. It links conmin
# and the io libraries for files, processes and plots; nothing of the propeller.
add_library(conmin_lab
  src/explain.cpp
  src/gradient_check.cpp
  src/history.cpp
  src/outputs.cpp
  src/pictures.cpp
  src/problem.cpp
  src/problem_expression.cpp
  src/problem_run.cpp
  src/verdict.cpp)
target_include_directories(conmin_lab PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${MUPARSER_INCLUDE_DIR})
target_compile_options(conmin_lab PRIVATE ${PROPOPT_WARNINGS})
target_link_libraries(conmin_lab PUBLIC conmin::conmin propopt_formats propopt_runtime propopt_plot
  propopt_base PRIVATE ${MUPARSER_LIBRARY})
