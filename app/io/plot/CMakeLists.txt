# propopt_plot: gnuplot figures: scripts whose every string is quoted (plot.hpp), written into the
# output folder and drawn by one gnuplot process per run (plot_batch.hpp).
add_library(propopt_plot
  src/plot.cpp
  src/plot_batch.cpp)
target_include_directories(propopt_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(propopt_plot PRIVATE ${PROPOPT_WARNINGS})
target_link_libraries(propopt_plot PUBLIC propopt_runtime propopt_base propopt::common)
