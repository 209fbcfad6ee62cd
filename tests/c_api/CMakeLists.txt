# The C interface (conmin/conmin_c.h) from a C99 program (label unit): its requests and report
# are compared with reference/conmin-legacy/manual_ex2_rosen_suzuki_analytic.
enable_language(C)
find_package(Python3 COMPONENTS Interpreter QUIET)
add_executable(conmin_c_api_test c_api_test.c)
set_target_properties(conmin_c_api_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_compile_options(conmin_c_api_test PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(conmin_c_api_test PRIVATE conmin::conmin m)
if(Python3_Interpreter_FOUND)
  set(REF ${PROJECT_SOURCE_DIR}/reference/conmin-legacy/manual_ex2_rosen_suzuki_analytic)
  add_test(NAME conmin_c_api_manual_ex2
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/fortran/compare_legacy_run.py
      --printout ${REF}/legacy-output.txt --calls ${REF}/calls.csv
      -- $<TARGET_FILE:conmin_c_api_test>)
else()
  add_test(NAME conmin_c_api_manual_ex2 COMMAND conmin_c_api_test)
endif()
set_tests_properties(conmin_c_api_manual_ex2 PROPERTIES LABELS unit)

# The example of conmin_c.h's header comment, cut out of the header at configure time (so it
# cannot drift from the text), compiled as C99 with the problem it leaves to the reader
# (header_example.c), and run: manual Example 2 must end at the legacy optimum.
file(READ ${PROJECT_SOURCE_DIR}/conmin/include/conmin/conmin_c.h conmin_c_header)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/conmin/include/conmin/conmin_c.h)
if(NOT conmin_c_header MATCHES "BEGIN EXAMPLE\n(.*)\n   END EXAMPLE")
  message(FATAL_ERROR "conmin_c.h: no example between BEGIN EXAMPLE and END EXAMPLE")
endif()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/header_example_body.c "${CMAKE_MATCH_1}\n")
add_executable(conmin_c_header_example header_example.c)
set_target_properties(conmin_c_header_example PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(conmin_c_header_example PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_include_directories(conmin_c_header_example PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(conmin_c_header_example PRIVATE conmin::conmin m)
add_test(NAME conmin_c_header_example COMMAND conmin_c_header_example)
set_tests_properties(conmin_c_header_example PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "^converged: [^\n]* after [0-9]+ iterations\n$")
