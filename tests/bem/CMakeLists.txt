# The blade element analysis alone (links only bem; the shipped proxy data are read by
# bem_test_support.hpp, a header-only support library that the coupling and io tests share).
add_library(bem_test_support INTERFACE)
target_include_directories(bem_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bem_test_support INTERFACE bem::bem)

propopt_add_test(bem_tests LABELS unit
  SOURCES section_test.cpp propeller_test.cpp element_test.cpp momentum_test.cpp proxy_tr640_test.cpp
  LIBS bem_test_support)
