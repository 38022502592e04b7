add_executable(waymark_bench_checkerboard
  main.cc
  frame_set.cc
  runner.cc
  scoring.cc
  report.cc
  opencv_methods.cc
  mrgingham_method.cc
  waymark_method.cc)
target_link_libraries(waymark_bench_checkerboard PRIVATE
  waymark_boards waymark_sim waymark_io Mrgingham::Mrgingham
  opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d
  waymark_bench_common nlohmann_json::nlohmann_json)
waymark_set_compile_options(waymark_bench_checkerboard)

# Smoke test: the harness runs every method on a tiny set (320x240, one frame of each kind) and
# writes JSON that parses and holds a row per method and grid. It asserts nothing about time or
# detection rates; the numbers come from the full run (bench/README.md).
if(WAYMARK_BUILD_TESTS)
  add_test(NAME bench/checkerboard_quick
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:waymark_bench_checkerboard>
            -DJSON=${CMAKE_CURRENT_BINARY_DIR}/checkerboard_smoke.json
            -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.cmake)
  set_tests_properties(bench/checkerboard_quick PROPERTIES TIMEOUT 120)
endif()
