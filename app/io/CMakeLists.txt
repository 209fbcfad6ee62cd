# The files and processes of propopt, as four libraries:
#   formats       generic input files: size-checked reading, JSON blocks, CSV, the reference data folder
#   runtime       signals and interrupts, child processes, the atomic output folder, progress lines
#   plot          gnuplot figures (scripts with quoted strings, one batch process)
#   case_formats  the propeller's files: the case file and its data tables, constraints, the
#                 optimization settings, the paper's published tables (uses coupling's typed Case)
add_subdirectory(formats)
add_subdirectory(runtime)
add_subdirectory(plot)
add_subdirectory(case_formats)
