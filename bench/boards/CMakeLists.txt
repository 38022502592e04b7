add_executable(waymark_bench_boards
  main.cc
  charuco_methods.cc
  corners.cc
  calibration.cc
  photos.cc)
target_link_libraries(waymark_bench_boards PRIVATE
  waymark_calib waymark_boards waymark_sim waymark_core waymark_bench_common
  opencv_core opencv_imgproc opencv_calib3d opencv_aruco nlohmann_json::nlohmann_json)
waymark_set_compile_options(waymark_bench_boards)

# Smoke test: the rendered sections run on a tiny set (two corner views, one calibration set of
# six views) and write JSON with a cell per method; every method finds corners within a pixel of
# the truth and no wrong ones on these mild views, which checks the ids and pixel conventions
# of the peer's wrapping (a wrong id or a half-pixel shift shows here). The photo section runs
# on its four photos: on choriginal both methods find the tutorial board's corners with the same
# ids and waymark's lie within a fraction of a pixel of OpenCV's and of cornerSubPix's, which
# checks the board's geometry. The numbers come from the full run (bench/README.md).
if(WAYMARK_BUILD_TESTS)
  add_test(NAME bench/boards_quick
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:waymark_bench_boards>
            -DJSON=${CMAKE_CURRENT_BINARY_DIR}/boards_smoke.json
            -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.cmake)
  set_tests_properties(bench/boards_quick PROPERTIES TIMEOUT 120)
endif()
