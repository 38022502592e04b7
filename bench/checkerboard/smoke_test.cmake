# Runs waymark_bench_checkerboard --smoke and checks its JSON (invoked by ctest with -DBENCH=...
# -DJSON=...; see CMakeLists.txt).
include(${CMAKE_CURRENT_LIST_DIR}/../common/run_harness_smoke.cmake)
if(NOT cell_count EQUAL 10)
  message(FATAL_ERROR "expected mode smoke and 10 cells (5 methods x 2 grids), got ${mode} and "
                      "${cell_count}")
endif()
foreach(i RANGE ${last})
  string(JSON method GET "${json}" cells ${i} method)
  string(JSON supported GET "${json}" cells ${i} supported)
  string(JSON grid GET "${json}" cells ${i} grid)
  if(supported)
    # Each supported cell ran on every frame: one with a board and one without.
    string(JSON frame_count LENGTH "${json}" cells ${i} frames)
    if(NOT frame_count EQUAL 2)
      message(FATAL_ERROR "${method} on ${grid}: expected 2 frames, got ${frame_count}")
    endif()
  elseif(NOT (method STREQUAL "mrgingham" AND grid STREQUAL "9x6"))
    message(FATAL_ERROR "${method} on ${grid} did not run")
  endif()
endforeach()
