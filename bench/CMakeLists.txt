# Benchmarks (Google Benchmark): single-run cost of the Figure 6.5b run with
# and without recording, and the cost of storing a run in the results file.
# Sweep throughput and memory are measured through the CLI by run_benchmarks.sh.
find_package(benchmark CONFIG QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found (apt-get install libbenchmark-dev): no benchmarks")
  return()
endif()
add_executable(aquasim_bench single_run_bench.cc)
target_link_libraries(aquasim_bench PRIVATE aquasim_core benchmark::benchmark)
target_compile_definitions(aquasim_bench PRIVATE AQUASIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
