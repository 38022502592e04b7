# Benchmarks against the peers. Each harness measures accuracy and speed on the same generated
# problems and writes a readable report plus JSON (see bench/README.md).

# mrgingham (Debian libmrgingham-dev) ships neither a CMake package nor a pkg-config file: just
# /usr/include/mrgingham/mrgingham.hh and libmrgingham.so, a C++ library built on OpenCV
# (core, imgproc; its .so pulls imgcodecs and features2d itself). Its header includes
# <opencv2/core/core.hpp>, so users of it also need OpenCV's include path.
find_path(MRGINGHAM_INCLUDE_DIR mrgingham/mrgingham.hh)
find_library(MRGINGHAM_LIBRARY mrgingham)
if(NOT MRGINGHAM_INCLUDE_DIR OR NOT MRGINGHAM_LIBRARY)
  message(FATAL_ERROR "The benchmarks need mrgingham (Debian libmrgingham-dev): install it with "
                      "scripts/setup.sh, or configure with -DWAYMARK_BUILD_BENCH=OFF")
endif()
add_library(mrgingham_peer INTERFACE)
target_include_directories(mrgingham_peer SYSTEM INTERFACE ${MRGINGHAM_INCLUDE_DIR})
target_link_libraries(mrgingham_peer INTERFACE ${MRGINGHAM_LIBRARY} opencv_core opencv_imgproc)

add_subdirectory(checkerboard)
