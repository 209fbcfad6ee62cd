include(GoogleTest)

# propopt_add_test(<name> LABELS <label...> SOURCES <file...> LIBS <target...>)
# One GoogleTest executable; every TEST in it becomes a CTest test carrying the labels
# (`unit`, `legacy`, `paper`), run from the source tree so that reference/ paths resolve.
function(propopt_add_test name)
  cmake_parse_arguments(T "" "" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_compile_options(${name} PRIVATE ${PROPOPT_WARNINGS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE PROPOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PROPOPT_BINARY="$<TARGET_FILE:propopt>")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(area support smoke conmin legacy fem bem coupling io studies cli faults paper conmin_diff fortran c_api
    packaging robustness fuzz docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
