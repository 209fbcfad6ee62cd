# propopt_coupling: the coupled aeroelastic analysis of the paper's Fig. 2 (blade plate model, load
# transfer, fixed-point loop) on the typed Case and its typed edits; links only fem and bem, no JSON, no files.
add_library(propopt_coupling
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
  src/stop_check.cpp)
target_include_directories(propopt_coupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(propopt_coupling PRIVATE ${PROPOPT_WARNINGS})
target_link_libraries(propopt_coupling PUBLIC fem::fem bem::bem propopt_base propopt::common)
