# The legacy reference cases and their problem functions, compiled once for both test programs.
add_library(conmin_test_support STATIC legacy_case.cpp reference_problems.cpp)
target_compile_options(conmin_test_support PRIVATE ${PROPOPT_WARNINGS})
target_include_directories(conmin_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(conmin_test_support PRIVATE PROPOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(conmin_test_support PUBLIC conmin::conmin PRIVATE nlohmann_json::nlohmann_json)

# Unit tests of the CONMIN port (label unit): legacy traces, options, APIs, report.
propopt_add_test(conmin_unit_tests LABELS unit
  SOURCES legacy_trace.cpp report_test.cpp api_test.cpp options_test.cpp extra_legacy_test.cpp
    direction_kernels_test.cpp in_place_answers_test.cpp
  LIBS conmin_test_support nlohmann_json::nlohmann_json)
# direction_kernels_test.cpp checks internal kernels of the library (conmin/src).
target_include_directories(conmin_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/conmin/src)

# The verdict (first-order check) and the read-only observer hook (label unit).
propopt_add_test(conmin_verdict_tests LABELS unit
  SOURCES verdict_observer_test.cpp final_point_check_test.cpp
  LIBS conmin_test_support nlohmann_json::nlohmann_json)

# The solver allocates only while it is built and while its scratch grows, never per request: a
# program of its own, because it counts every allocation through a replaced global operator new.
propopt_add_test(conmin_allocation_tests LABELS unit
  SOURCES allocation_test.cpp
  LIBS conmin_test_support)
