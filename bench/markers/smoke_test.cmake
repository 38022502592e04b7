# Runs waymark_bench_markers --smoke and checks its JSON (invoked by ctest with -DBENCH=...
# -DJSON=...; see CMakeLists.txt).
include(${CMAKE_CURRENT_LIST_DIR}/../common/run_harness_smoke.cmake)
# 7 methods (waymark, waymark_d2, waymark_d4, apriltag_d2, apriltag_d1, opencv, opencv_subpix)
# x 4 buckets.
if(NOT cell_count EQUAL 28)
  message(FATAL_ERROR "expected mode smoke and 28 cells (7 methods x 4 buckets), got ${mode} and "
                      "${cell_count}")
endif()
foreach(i RANGE ${last})
  string(JSON method GET "${json}" cells ${i} method)
  string(JSON bucket GET "${json}" cells ${i} bucket)
  string(JSON supported GET "${json}" cells ${i} supported)
  if(NOT supported)
    message(FATAL_ERROR "${method} did not run on ${bucket}")
  endif()
  # Every supported cell ran on every frame of its bucket (one each; the empty bucket one).
  string(JSON frame_count LENGTH "${json}" cells ${i} frames)
  if(NOT frame_count EQUAL 1)
    message(FATAL_ERROR "${method} on ${bucket}: expected 1 frame, got ${frame_count}")
  endif()
  string(JSON rate_type TYPE "${json}" cells ${i} detection_rate)
  if(bucket STREQUAL "empty")
    if(NOT rate_type STREQUAL "NULL")
      message(FATAL_ERROR "${method} on empty: a detection rate without markers")
    endif()
  elseif(NOT rate_type STREQUAL "NUMBER")
    message(FATAL_ERROR "${method} on ${bucket}: no detection rate")
  endif()
endforeach()

# ViSP's photo: its truth is libapriltag's corners at full resolution, so apriltag_d1 must find
# every tag with a mean offset far below the 0.5 px of a wrong pixel convention (a wrong corner
# order would miss every tag).
foreach(i RANGE ${last})
  string(JSON method GET "${json}" cells ${i} method)
  string(JSON bucket GET "${json}" cells ${i} bucket)
  if(bucket STREQUAL "visp_photo" AND method STREQUAL "apriltag_d1")
    string(JSON rate GET "${json}" cells ${i} detection_rate)
    string(JSON dx GET "${json}" cells ${i} mean_offset_px 0)
    string(JSON dy GET "${json}" cells ${i} mean_offset_px 1)
    if(NOT rate EQUAL 1 OR dx GREATER 0.1 OR dx LESS -0.1 OR dy GREATER 0.1 OR dy LESS -0.1)
      message(FATAL_ERROR "apriltag_d1 on visp_photo: detection rate ${rate}, mean offset "
                          "(${dx}, ${dy}) px; expected 1 and under 0.1 px: is the ViSP truth "
                          "converted right (visp_data.cc)?")
    endif()
  endif()
endforeach()
