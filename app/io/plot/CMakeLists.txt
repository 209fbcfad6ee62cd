# propopt_plot: gnuplot figures: scripts whose every string is quoted (plot.hpp), written into the
# output folder and drawn by one gnuplot process per run (plot_batch.hpp).
propopt_library(propopt_plot
  SOURCES
    src/plot.cpp
    src/plot_batch.cpp
  PUBLIC propopt_runtime propopt_base propopt::common)
