# libconmin_fortran: the legacy entry point CALL CONMIN(...) with COMMON /CNMN1/ and /CONSAV/ for
# unmodified Fortran 77 programs (legacy_conmin.cpp, legacy_unit6.f90), and the module
# conmin_bindings (ISO_C_BINDING over conmin/conmin_c.h) for new Fortran code.
add_library(conmin_fortran legacy_conmin.cpp legacy_unit6.f90 conmin_bindings.f90)
add_library(conmin::conmin_fortran ALIAS conmin_fortran)
target_link_libraries(conmin_fortran PUBLIC conmin)
target_compile_options(conmin_fortran PRIVATE
  $<$<COMPILE_LANGUAGE:CXX>:${CONMIN_WARNINGS} -ffp-contract=off>
  $<$<COMPILE_LANGUAGE:Fortran>:-Wall>)
set_target_properties(conmin_fortran PROPERTIES EXPORT_NAME conmin_fortran
  Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/modules
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
conmin_map_source_paths(conmin_fortran)
target_include_directories(conmin_fortran PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/modules>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/conmin/fortran>)

install(TARGETS conmin_fortran EXPORT conminTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The .mod of the compiler that built the library, and the module's source for any other
# Fortran 2003 compiler (it needs only libconmin; conmin/README.md gives the command).
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/modules/conmin_bindings.mod conmin_bindings.f90
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/conmin/fortran)

# gfortran -std=legacy driver.f $(pkg-config --libs conmin-fortran) -o driver
conmin_write_pkgconfig(NAME conmin-fortran
  DESCRIPTION "Legacy CONMIN entry point (CALL CONMIN, COMMON /CNMN1/) and Fortran module"
  TARGETS conmin_fortran conmin SYSTEM_LIBS "-lstdc++ -lm -pthread"
  BUILD_INCLUDES ${CMAKE_CURRENT_BINARY_DIR}/modules INSTALL_INCLUDES conmin/fortran)
