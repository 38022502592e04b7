# A program built against the installed waymark package, as a user's project would be:
#   cmake --install build --prefix /opt/waymark
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=/opt/waymark
#   cmake --build build-example
#   build-example/detect_markers aruco_6x6_250 photo.jpg
# .ci/run builds and runs it on every change, so the installed headers and package stay usable.
cmake_minimum_required(VERSION 3.22)
project(waymark_example LANGUAGES CXX)

find_package(waymark REQUIRED)

add_executable(detect_markers detect_markers.cc)
target_link_libraries(detect_markers PRIVATE waymark::waymark)
