# propopt_coupling: the coupled aeroelastic analysis of the paper's Fig. 2 (blade plate model, load
# transfer, fixed-point loop) on the typed Case and its typed edits; links only fem and bem, no JSON, no files.
propopt_library(propopt_coupling
  SOURCES
    src/aeroelastic.cpp
    src/aeroelastic_loop.cpp
    src/blade_structure.cpp
    src/case.cpp
    src/case_keys.cpp
    src/case_keys_markdown.cpp
    src/case_settings.cpp
    src/laminate_spec.cpp
    src/ply_order.cpp
    src/ply_stress.cpp
    src/stop_check.cpp
  PUBLIC fem::fem bem::bem propopt_base propopt::common)
