# Finds mrgingham (Debian libmrgingham-dev), the checkerboard benchmark's peer. It ships neither a
# CMake package nor a pkg-config file: just <mrgingham/mrgingham.hh> and libmrgingham.so, a C++
# library built on OpenCV (its .so pulls imgcodecs and features2d itself). Its header includes
# <opencv2/core/core.hpp>, so the imported target Mrgingham::Mrgingham carries OpenCV's core and
# imgproc (find OpenCV first). Gives Mrgingham_FOUND.
find_path(Mrgingham_INCLUDE_DIR mrgingham/mrgingham.hh)
find_library(Mrgingham_LIBRARY mrgingham)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Mrgingham
  REQUIRED_VARS Mrgingham_LIBRARY Mrgingham_INCLUDE_DIR
  REASON_FAILURE_MESSAGE "Debian libmrgingham-dev provides it")
mark_as_advanced(Mrgingham_INCLUDE_DIR Mrgingham_LIBRARY)

if(Mrgingham_FOUND AND NOT TARGET Mrgingham::Mrgingham)
  add_library(Mrgingham::Mrgingham UNKNOWN IMPORTED)
  set_target_properties(Mrgingham::Mrgingham PROPERTIES
    IMPORTED_LOCATION ${Mrgingham_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${Mrgingham_INCLUDE_DIR}
    INTERFACE_LINK_LIBRARIES "opencv_core;opencv_imgproc")
endif()
