# fem: first-order shear deformation laminated plate finite elements (9-node Lagrange quadrilaterals):
# stiffness, consistent loads, solvers and modes; no files, no global state.
file(GLOB FEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fem ${FEM_SOURCES})
add_library(fem::fem ALIAS fem)
target_include_directories(fem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(fem PRIVATE ${PROPOPT_WARNINGS})

# LAPACK for the banded Cholesky, which several threads call at once without a lock: it must be a
# thread-safe build. Default: Debian's threaded OpenBLAS (libopenblas0-pthread, scripts/setup.sh),
# linked by its full path, so that the run-time alternative for liblapack.so.3 (often the serial
# OpenBLAS, which races: OpenBLAS #2126) does not decide; fem limits it to one thread per call.
# Another thread-safe LAPACK: -DPROPOPT_LAPACK_LIBRARIES="<libraries>".
set(PROPOPT_LAPACK_LIBRARIES "" CACHE STRING "Thread-safe LAPACK for fem (default: Debian's threaded OpenBLAS)")
if(NOT PROPOPT_LAPACK_LIBRARIES)
  find_library(PROPOPT_OPENBLAS_PTHREAD NAMES libopenblas.so.0 openblas
               PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/openblas-pthread NO_DEFAULT_PATH)
  if(NOT PROPOPT_OPENBLAS_PTHREAD)
    message(FATAL_ERROR "fem needs a thread-safe LAPACK: install libopenblas0-pthread "
                        "(scripts/setup.sh) or set PROPOPT_LAPACK_LIBRARIES")
  endif()
  set(PROPOPT_LAPACK_LIBRARIES ${PROPOPT_OPENBLAS_PTHREAD})
endif()
# Spectra (header-only, Debian libspectra-dev): the Lanczos eigensolver of the modal analysis.
find_package(Spectra 1.0 CONFIG REQUIRED)
target_link_libraries(fem PUBLIC Eigen3::Eigen PRIVATE propopt::common ${PROPOPT_LAPACK_LIBRARIES} Threads::Threads Spectra::Spectra)
