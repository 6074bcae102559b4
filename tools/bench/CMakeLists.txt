# quintess-bench: ours vs OpenSubdiv, bandwidth bound, lavapipe (docs/PERFORMANCE.md). Needs no
# Google Benchmark: it prints a table of same-run ratios, or JSON with --json.
set(_qb_gpu_default OFF)
if(EXISTS ${PROJECT_SOURCE_DIR}/host/src/vk/vk_evaluator.cpp AND EXISTS ${PROJECT_SOURCE_DIR}/host/include/quintess/vk_evaluator.h)
  set(_qb_gpu_default ON)
endif()
option(QUINTESS_BENCH_GPU "quintess-bench measures the Vulkan compute evaluator" ${_qb_gpu_default})
add_executable(quintess-bench quintess_bench.cpp bench_memory.cpp bench_meshes.cpp bench_osd.cpp bench_plot.cpp
  bench_pose.cpp)
target_link_libraries(quintess-bench PRIVATE qt_pose qt_g1 qt_mesh qt_bb qt_image qt_eval qt_patch qt_io quintess_opensubdiv
  nlohmann_json::nlohmann_json Eigen3::Eigen Threads::Threads quintess_build_flags)
if(QUINTESS_BENCH_GPU)
  target_sources(quintess-bench PRIVATE bench_cull.cpp)
  target_link_libraries(quintess-bench PRIVATE qt_vk qt_render qt_shaders Vulkan::Vulkan)
  target_compile_definitions(quintess-bench PRIVATE QUINTESS_BENCH_GPU=1)
endif()
# Its smoke test (ctest quintess_bench_smoke) is registered in tests/bench/tests.cmake.

# Benchmarks (Google Benchmark, Debian libbenchmark-dev). Each links only the areas it measures,
# so it builds while other areas are mid-edit.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: benchmarks skipped")
  return()
endif()

add_executable(quintess-bench-bb bench_bb.cpp)
target_link_libraries(quintess-bench-bb PRIVATE qt_bb qt_eval qt_patch qt_io benchmark::benchmark quintess_build_flags)
