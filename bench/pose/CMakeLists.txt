add_executable(waymark_bench_pose
  main.cc
  pose_method.cc
  pose_error.cc
  accuracy.cc
  agv.cc
  sheet_pose.cc
  ambiguity.cc
  speed.cc
  visp.cc)
target_link_libraries(waymark_bench_pose PRIVATE
  waymark_maps waymark_pose waymark_detect waymark_sim waymark_markers AprilTag::AprilTag
  opencv_core opencv_calib3d waymark_bench_marker_methods waymark_bench_visp waymark_bench_common
  nlohmann_json::nlohmann_json)
waymark_set_compile_options(waymark_bench_pose)

# Smoke test: every section runs on a tiny set (two 640x480 buckets of two frames, one AGV frame,
# two ambiguity frames, one speed frame, ViSP's 640x480 renders and photo) and writes JSON with a
# cell per method; on the clean bucket and on ViSP's images every method's pose must be near the
# truth, which checks the peers' frame conversions and ViSP's truth's (a wrong frame is a
# 180-degree error). The numbers come from the full run (bench/README.md).
if(WAYMARK_BUILD_TESTS)
  add_test(NAME bench/pose_quick
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:waymark_bench_pose>
            -DJSON=${CMAKE_CURRENT_BINARY_DIR}/pose_smoke.json
            -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.cmake)
  set_tests_properties(bench/pose_quick PROPERTIES TIMEOUT 120)
endif()
