# propopt_library(<name> SOURCES <file...> [PUBLIC <target...>] [PRIVATE <target...>])
# One library of app/ or tools/: its sources, its include/ folder as the only include directory it
# gives (its public headers, under its own prefix: a target that does not link it cannot include
# them), the project's warnings, and the libraries it uses.
function(propopt_library name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} ${L_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_options(${name} PRIVATE ${PROPOPT_WARNINGS})
  if(L_PUBLIC)
    target_link_libraries(${name} PUBLIC ${L_PUBLIC})
  endif()
  if(L_PRIVATE)
    target_link_libraries(${name} PRIVATE ${L_PRIVATE})
  endif()
endfunction()
