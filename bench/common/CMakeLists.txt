# What the benchmark harnesses share: the command line and report plumbing, statistics, and the
# natural photos.
add_library(waymark_bench_common STATIC harness_main.cc natural_photos.cc statistics.cc)
target_include_directories(waymark_bench_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(waymark_bench_common
  PUBLIC nlohmann_json::nlohmann_json opencv_core
  PRIVATE waymark_core waymark_io opencv_imgproc opencv_imgcodecs CLI11::CLI11)
waymark_set_compile_options(waymark_bench_common)
