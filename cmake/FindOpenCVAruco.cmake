# Finds OpenCV's contrib aruco module (Debian libopencv-contrib-dev), a peer of the marker
# benchmark and of the tests that compare prints with OpenCV's. OpenCV's own package defines the
# target opencv_aruco when its build has the module (asked for here as an optional component, so
# its absence is no error); this adds the check that the header is installed. Gives
# OpenCVAruco_FOUND; link opencv_aruco.
find_package(OpenCV QUIET OPTIONAL_COMPONENTS aruco)
find_path(OpenCVAruco_INCLUDE_DIR opencv2/aruco.hpp HINTS ${OpenCV_INCLUDE_DIRS})

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenCVAruco
  REQUIRED_VARS OpenCVAruco_INCLUDE_DIR OpenCV_aruco_FOUND
  REASON_FAILURE_MESSAGE "Debian libopencv-contrib-dev provides it")
mark_as_advanced(OpenCVAruco_INCLUDE_DIR)
