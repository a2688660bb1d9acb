# Benchmarks. The run_* scripts take a build dir and are run by hand (they print timings
# and never fail on time); only the kernels' smoke run is a ctest test, and it asserts
# correctness (each benchmark checks its kernel's answer first), not speed.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_kernels kernels.cpp)
  target_link_libraries(bench_kernels PRIVATE thom_core benchmark::benchmark)
  add_test(NAME bench_kernels_smoke
    COMMAND bench_kernels --benchmark_min_time=0.001)
  set_tests_properties(bench_kernels_smoke PROPERTIES
    FAIL_REGULAR_EXPRESSION "ERROR OCCURRED" TIMEOUT 60 LABELS bench)
else()
  message(STATUS "Google Benchmark not found: bench_kernels is not built")
endif()

# The master under load with synthetic units (tests/bench/run_master_throughput runs it
# under mpirun with many oversubscribed ranks). Not a ctest test.
if(TARGET thom_parallel)
  add_executable(bench_master_throughput master_throughput.cpp)
  target_link_libraries(bench_master_throughput PRIVATE thom_parallel)
endif()
