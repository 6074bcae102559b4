# ctest quintess_bench_smoke (registered in tests/bench/tests.cmake): runs quintess-bench
# --quick --json on tiny inputs and checks the interchange keys (docs/PERFORMANCE.md): present,
# numbers, finite and > 0. The lavapipe keys may be 0 only when the bench reports the GPU
# evaluator (lavapipe_available) or the compute construction (lavapipe_pose_available) as
# unavailable. The per-pose stage runs on icosphere(3) and its flipped twin (1,280 faces each),
# every method, 3 poses. No timing assertions.
execute_process(
  COMMAND ${BENCH} --quick --json --max-faces 1300 --grid 40 --eval-points 20000 --poses 3
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "quintess-bench exited with ${rc}\n${err}\n${out}")
endif()
string(JSON available ERROR_VARIABLE e GET "${out}" lavapipe_available)
if(e)
  message(FATAL_ERROR "not JSON or no lavapipe_available: ${e}\n${out}")
endif()
string(JSON pose_available ERROR_VARIABLE e GET "${out}" lavapipe_pose_available)
if(e)
  message(FATAL_ERROR "no lavapipe_pose_available: ${e}")
endif()
foreach(key build_time_ratio_vs_osd eval_d1_speedup_vs_osd eval_pos_fraction_of_bandwidth
            lavapipe_compute_vs_cpu osd_build_us_per_face ours_build_us_per_face osd_eval_d1_mpts
            ours_eval_d1_mpts ours_eval_pos_mpts bandwidth_bound_mpts lavapipe_compute_mpts faces
            lavapipe_copy_bound_mpts lavapipe_compute_fraction_of_copy_bound
            deform_local_us_per_face deform_global_us_per_face deform_lavapipe_us_per_face
            osd_deform_us_per_face deform_local_vs_osd lavapipe_construct_fraction_of_copy_bound)
  string(JSON value ERROR_VARIABLE e GET "${out}" ${key})
  if(e)
    message(FATAL_ERROR "key ${key} missing: ${e}")
  endif()
  string(JSON type TYPE "${out}" ${key})
  if(NOT type STREQUAL "NUMBER")
    message(FATAL_ERROR "key ${key} is ${type}, not a number: ${value}")
  endif()
  if(key MATCHES "^lavapipe_comp|^lavapipe_copy" AND NOT available)
    message(STATUS "${key} = ${value} (lavapipe unavailable)")
    continue()
  endif()
  if(key MATCHES "^deform_lavapipe|^lavapipe_construct" AND NOT pose_available)
    message(STATUS "${key} = ${value} (lavapipe compute construction unavailable)")
    continue()
  endif()
  # Finite and positive: a plain decimal or exponent form greater than zero (nan, inf, null,
  # 0 and negatives are rejected).
  if(NOT value MATCHES "^[0-9]+(\\.[0-9]*)?([eE][-+]?[0-9]+)?$" OR value EQUAL 0)
    message(FATAL_ERROR "key ${key} = ${value}: not a finite positive number")
  endif()
  message(STATUS "${key} = ${value}")
endforeach()
# The culling stage's ratios (bench_cull.h), when the bench drew at all (GPU builds with a
# tessellation device).
string(JSON cull_available ERROR_VARIABLE e GET "${out}" cull_available)
if(e OR NOT cull_available)
  message(STATUS "culling figures unavailable")
else()
  foreach(key cull_none_draw_ms cull_none_half_draw_ms cull_back_time_ratio cull_frustum_half_time_ratio
              cull_both_half_time_ratio cull_none_tes_vertices cull_back_vertex_ratio
              cull_frustum_half_vertex_ratio cull_both_half_vertex_ratio cull_batched_draws
              cull_unbatched_draw_ms cull_batching_time_ratio cull_unbatched_vertex_ratio)
    string(JSON value ERROR_VARIABLE e GET "${out}" ${key})
    if(e OR NOT value MATCHES "^[0-9]+(\\.[0-9]*)?([eE][-+]?[0-9]+)?$" OR value EQUAL 0)
      message(FATAL_ERROR "key ${key} = ${value}: missing or not a finite positive number ${e}")
    endif()
    message(STATUS "${key} = ${value}")
  endforeach()
  # Culling can only drop vertices.
  foreach(key cull_back_vertex_ratio cull_frustum_half_vertex_ratio cull_both_half_vertex_ratio)
    string(JSON value GET "${out}" ${key})
    if(value GREATER 1)
      message(FATAL_ERROR "key ${key} = ${value} > 1")
    endif()
  endforeach()
  # The CPU devices' batches are more than one vkCmdDraw for the bench's mesh, and whether the
  # library batches here is said.
  string(JSON draws GET "${out}" cull_batched_draws)
  if(draws LESS 2)
    message(FATAL_ERROR "cull_batched_draws = ${draws}: the batched draw was not batched")
  endif()
  string(JSON kind ERROR_VARIABLE e TYPE "${out}" cull_library_batches)
  if(e OR NOT kind STREQUAL "BOOLEAN")
    message(FATAL_ERROR "cull_library_batches: ${kind} ${e}, not a boolean")
  endif()
endif()
# The per-pose rows: one per mesh, the flipped icosphere among them, with irregular vertices.
string(JSON rows ERROR_VARIABLE e LENGTH "${out}" poses)
if(e OR rows LESS 2)
  message(FATAL_ERROR "poses: ${rows} rows (${e})")
endif()
string(JSON mesh GET "${out}" poses 1 mesh)
string(JSON irregular GET "${out}" poses 1 irregular_vertices)
string(JSON vertices GET "${out}" poses 1 vertices)
math(EXPR half "${vertices} / 2")
if(NOT mesh MATCHES "^flipped" OR NOT irregular GREATER half)
  message(FATAL_ERROR "poses row 1 is ${mesh} with ${irregular} of ${vertices} vertices irregular")
endif()
message(STATUS "${mesh}: ${irregular} of ${vertices} vertices irregular")
