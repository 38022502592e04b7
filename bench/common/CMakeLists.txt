# What the benchmark harnesses share: the command line and report plumbing, statistics, and the
# natural photos and OpenCV's ChArUco tutorial photos.
add_library(waymark_bench_common STATIC
  harness_main.cc natural_photos.cc charuco_photos.cc statistics.cc)
target_include_directories(waymark_bench_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(waymark_bench_common
  PUBLIC nlohmann_json::nlohmann_json opencv_core
  PRIVATE waymark_core waymark_io opencv_imgproc opencv_imgcodecs CLI11::CLI11)
waymark_set_compile_options(waymark_bench_common)

# The marker detectors under test, wrapped alike (marker_method.h): waymark, AprilTag 3 and
# OpenCV's aruco, with their corners converted to waymark's convention. Shared by bench/markers
# and bench/pose.
if(marker_peers)
  add_library(waymark_bench_marker_methods STATIC
    waymark_method.cc apriltag_method.cc opencv_method.cc printed_square.cc)
  target_include_directories(waymark_bench_marker_methods PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(waymark_bench_marker_methods
    PUBLIC waymark_detect waymark_markers AprilTag::AprilTag opencv_core
    PRIVATE opencv_aruco)
  waymark_set_compile_options(waymark_bench_marker_methods)
endif()

# ViSP's AprilTag images with their cameras, sizes and poses (visp_apriltag.h): bench/markers
# scores corners on them, bench/pose poses.
if(marker_peers)
  add_library(waymark_bench_visp STATIC visp_apriltag.cc)
  target_include_directories(waymark_bench_visp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(waymark_bench_visp
    PUBLIC waymark_core opencv_core
    PRIVATE waymark_markers opencv_imgcodecs)
  waymark_set_compile_options(waymark_bench_visp)
endif()
