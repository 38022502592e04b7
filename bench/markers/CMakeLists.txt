add_executable(waymark_bench_markers
  main.cc
  buckets.cc
  frame_set.cc
  visp_data.cc
  nearest_foreign_codes.cc
  runner.cc
  scoring.cc
  report.cc)
target_link_libraries(waymark_bench_markers PRIVATE
  waymark_detect waymark_sim waymark_markers waymark_io AprilTag::AprilTag
  opencv_core opencv_imgproc opencv_imgcodecs opencv_aruco
  waymark_bench_marker_methods waymark_bench_visp waymark_bench_common nlohmann_json::nlohmann_json)
waymark_set_compile_options(waymark_bench_markers)

# Smoke test: the harness runs every method on a tiny set (320x240, one frame per bucket, and
# ViSP's photo) and writes JSON that parses and holds a row per method and bucket. It asserts
# nothing about time or detection rates, except that AprilTag finds every tag of ViSP's photo
# where that truth (AprilTag's own corners) says, which checks its conversion; the numbers come
# from the full run (bench/README.md).
if(WAYMARK_BUILD_TESTS)
  add_test(NAME bench/markers_quick
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:waymark_bench_markers>
            -DJSON=${CMAKE_CURRENT_BINARY_DIR}/markers_smoke.json
            -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.cmake)
  set_tests_properties(bench/markers_quick PROPERTIES TIMEOUT 120)
endif()
