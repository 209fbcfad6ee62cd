# fem: first-order shear deformation laminated plate finite elements (9-node Lagrange quadrilaterals):
# stiffness, consistent loads, solvers and modes; no files, no global state. Installed with
# `cmake --install` as the CMake package fem (find_package(fem) ; target_link_libraries(app PRIVATE
# fem::fem)) and the pkg-config file fem.pc.
add_library(fem
  src/banded_cholesky.cpp
  src/blas_buffers.cpp
  src/element_api.cpp
  src/element_matrix.cpp
  src/fields.cpp
  src/interior_condensation.cpp
  src/laminate.cpp
  src/loads.cpp
  src/mass_matrix.cpp
  src/mesh.cpp
  src/mesh_geometry.cpp
  src/modal.cpp
  src/mode_classification.cpp
  src/plate_model.cpp
  src/ply_stress.cpp
  src/quad9.cpp
  src/sparse_cholesky.cpp
  src/supports.cpp)
add_library(fem::fem ALIAS fem)
target_include_directories(fem PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(fem PUBLIC cxx_std_20)
target_compile_options(fem PRIVATE ${PROPOPT_WARNINGS})

# LAPACK for the banded Cholesky, which several threads call at once without a lock: it must be a
# thread-safe build. Default: Debian's threaded OpenBLAS (libopenblas0-pthread, scripts/setup.sh),
# linked by its full path, so that the run-time alternative for liblapack.so.3 (often the serial
# OpenBLAS, which races: OpenBLAS #2126) does not decide; fem limits it to one thread per call.
# Override: -DPROPOPT_LAPACK_LIBRARIES="<libraries>" (another thread-safe LAPACK; it wins over both
# the default and the fallback). Fallback, when the threaded OpenBLAS is not at its Debian path:
# find_package(LAPACK), with a warning, since CMake cannot tell whether the LAPACK it finds is
# thread-safe (docs/building.md).
set(PROPOPT_LAPACK_LIBRARIES "" CACHE STRING "Thread-safe LAPACK for fem (default: Debian's threaded OpenBLAS)")
if(PROPOPT_LAPACK_LIBRARIES)
  set(FEM_LAPACK_LIBRARIES ${PROPOPT_LAPACK_LIBRARIES})
else()
  find_library(PROPOPT_OPENBLAS_PTHREAD NAMES libopenblas.so.0 openblas
               PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/openblas-pthread NO_DEFAULT_PATH)
  if(PROPOPT_OPENBLAS_PTHREAD)
    set(FEM_LAPACK_LIBRARIES ${PROPOPT_OPENBLAS_PTHREAD})
  else()
    find_package(LAPACK REQUIRED)
    list(JOIN LAPACK_LIBRARIES " " found)
    message(WARNING "fem: Debian's threaded OpenBLAS (libopenblas0-pthread, scripts/setup.sh) is not "
      "at /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/openblas-pthread; fem links the LAPACK that "
      "find_package(LAPACK) found: ${found}. fem calls it from several threads at once, so it must "
      "be a thread-safe build (the serial OpenBLAS is not): install libopenblas0-pthread or set "
      "PROPOPT_LAPACK_LIBRARIES to a thread-safe LAPACK (docs/building.md).")
    set(FEM_LAPACK_LIBRARIES ${LAPACK_LIBRARIES})
  endif()
endif()
# bench_fem_factor_limit calls dpbtrf and dgemm itself: the same LAPACK (bench/CMakeLists.txt).
set(FEM_LAPACK_LIBRARIES ${FEM_LAPACK_LIBRARIES} PARENT_SCOPE)
# Spectra (header-only, Debian libspectra-dev): the Lanczos eigensolver of the modal analysis.
# It and propopt::common are used inside fem's sources only, so an installed fem needs neither.
find_package(Spectra 1.0 CONFIG REQUIRED)
target_link_libraries(fem PUBLIC Eigen3::Eigen
  PRIVATE Threads::Threads $<BUILD_INTERFACE:propopt::common> $<BUILD_INTERFACE:Spectra::Spectra> ${FEM_LAPACK_LIBRARIES})

list(JOIN FEM_LAPACK_LIBRARIES " " fem_lapack_flags)
propopt_install_library(fem
  DESCRIPTION "FSDT laminated plate finite elements (9-node quadrilaterals)"
  DEPENDENCIES "Eigen3 3.3 NO_MODULE" "Threads"
  PKGCONFIG_REQUIRES eigen3
  PKGCONFIG_LIBS "${fem_lapack_flags} -pthread")
