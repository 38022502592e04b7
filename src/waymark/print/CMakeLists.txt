# Pages to print: a vector page and its SVG, PDF and PNG writers, and the sheets of markers and
# checkerboards laid out on paper. Kept out of markers and boards so that linking a detector
# needs none of io's files, video or YAML.
waymark_add_module(print
  SOURCES vector_page.cc board_page.cc marker_sheet.cc checkerboard_sheet.cc charuco_sheet.cc
          grid_sheet.cc
  DEPENDS waymark_core waymark_io waymark_markers waymark_boards opencv_imgproc opencv_imgcodecs)
if(WAYMARK_BUILD_TESTS)
  waymark_add_test(print vector_page_test.cc)
  waymark_add_test(print checkerboard_sheet_test.cc)
  waymark_add_test(print charuco_sheet_test.cc)
  # Printed, then rendered as a target and solved (tests may use any module).
  waymark_add_test(print grid_sheet_test.cc DEPENDS waymark_sim waymark_pose)
  waymark_add_test(print marker_sheet_test.cc PEERS OpenCVAruco DEPENDS opencv_aruco)
endif()
