# Benchmarks (Google Benchmark, Debian libbenchmark-dev). Each links only the areas it measures,
# so it builds while other areas are mid-edit.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: benchmarks skipped")
  return()
endif()

add_executable(quintess-bench-bb bench_bb.cpp)
target_link_libraries(quintess-bench-bb PRIVATE qt_bb qt_common benchmark::benchmark quintess_build_flags)
