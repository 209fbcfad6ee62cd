# propopt_case_formats: the propeller's files read into typed structs: the case file (Case, its
# sections and airfoil tables), the design constraints, the optimization settings and their edits,
# the paper's published tables; the command-line overrides of a case (case_overrides.hpp).
propopt_library(propopt_case_formats
  SOURCES
    src/airfoil_table.cpp
    src/bem_case.cpp
    src/case_file.cpp
    src/case_key_values.cpp
    src/case_overrides.cpp
    src/comparison_paper.cpp
    src/design_constraints.cpp
    src/optimize_settings.cpp
    src/optimize_settings_edit.cpp
  PUBLIC propopt_formats propopt_coupling conmin::conmin)
