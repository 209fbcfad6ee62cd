# One Google Benchmark executable per bench/<name>.cpp, named bench_<name>.
set(PROPOPT_BENCHMARKS aeroelastic bem_sweep conmin_overhead conmin_parallel_fd conmin_problem
  conmin_reverse_loop fem_factor_limit fem_solve reproduce search)
foreach(name IN LISTS PROPOPT_BENCHMARKS)
  add_executable(bench_${name} ${name}.cpp)
  target_compile_options(bench_${name} PRIVATE ${PROPOPT_WARNINGS})
  target_compile_definitions(bench_${name} PRIVATE PROPOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(bench_${name} PRIVATE propopt_studies conmin_lab benchmark::benchmark)
endforeach()
# bench_fem_factor_limit calls dpbtrf and dgemm itself: the LAPACK fem links (fem/CMakeLists.txt).
target_link_libraries(bench_fem_factor_limit PRIVATE ${FEM_LAPACK_LIBRARIES})
