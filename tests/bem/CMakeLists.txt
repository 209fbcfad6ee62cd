# The blade element analysis alone (links only bem; the shipped proxy data are read by bem_test_support.hpp).
propopt_add_test(bem_tests LABELS unit
  SOURCES section_test.cpp propeller_test.cpp element_test.cpp momentum_test.cpp proxy_tr640_test.cpp
  LIBS bem::bem)
