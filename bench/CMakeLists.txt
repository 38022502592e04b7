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

# AprilTag 3 (Debian libapriltag-dev 3.3) ships a pkg-config file that names only -lapriltag
# (its headers are included as <apriltag/apriltag.h> from /usr/include); look for it there, and
# else for the header and library directly.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(APRILTAG QUIET IMPORTED_TARGET apriltag)
endif()
add_library(apriltag_peer INTERFACE)
if(APRILTAG_FOUND)
  target_link_libraries(apriltag_peer INTERFACE PkgConfig::APRILTAG)
else()
  find_path(APRILTAG_INCLUDE_DIR apriltag/apriltag.h)
  find_library(APRILTAG_LIBRARY apriltag)
  if(NOT APRILTAG_INCLUDE_DIR OR NOT APRILTAG_LIBRARY)
    message(FATAL_ERROR "The benchmarks need AprilTag 3 (Debian libapriltag-dev): install it "
                        "with scripts/setup.sh, or configure with -DWAYMARK_BUILD_BENCH=OFF")
  endif()
  target_include_directories(apriltag_peer SYSTEM INTERFACE ${APRILTAG_INCLUDE_DIR})
  target_link_libraries(apriltag_peer INTERFACE ${APRILTAG_LIBRARY})
endif()

add_subdirectory(common)
add_subdirectory(checkerboard)
add_subdirectory(markers)
