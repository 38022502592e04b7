cmake_minimum_required(VERSION 3.22)
project(waymark VERSION 0.1.0 LANGUAGES CXX)

option(WAYMARK_WERROR "Treat compiler warnings as errors" OFF)
option(WAYMARK_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(WAYMARK_BUILD_TESTS "Build the unit tests" ON)
option(WAYMARK_BUILD_BENCH "Build the benchmarks whose peer libraries are found" ON)
option(WAYMARK_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang; instruments every target)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# libFuzzer and its -fsanitize=fuzzer flags exist only in clang.
if(WAYMARK_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "WAYMARK_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(WaymarkHelpers)
include(GNUInstallDirs)

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# Ceres 2.1 (Debian libceres-dev): the bundle adjustment of map building, in maps only.
find_package(Ceres 2.1 REQUIRED)

# Peers: only bench/ and the tests that compare against them use them, and each of those is left
# out, with a message naming what is missing, where its peers are not found (waymark_peers_found).
# Configure with -DCMAKE_DISABLE_FIND_PACKAGE_<peer>=ON to build as if one were not installed.
find_package(AprilTag)
find_package(Mrgingham)
find_package(OpenCVAruco)

if(WAYMARK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

add_subdirectory(src/waymark)
add_subdirectory(apps/waymark)
if(WAYMARK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(WAYMARK_FUZZ)
  add_subdirectory(fuzz)
endif()

include(CMakePackageConfigHelpers)
install(EXPORT waymarkTargets NAMESPACE waymark:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/waymark)
configure_package_config_file(cmake/waymarkConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/waymarkConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/waymark)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/waymarkConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/waymarkConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/waymarkConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/waymark)
