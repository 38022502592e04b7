waymark_add_module(boards
  SOURCES checkerboard.cc checkerboard_centre.cc target_spec.cc
          charuco_print.cc grid_print.cc marker_board.cc
          board_detector.cc
          checkerboard_detector.cc
          internal/binomial_blur.cc
          internal/board_orientation.cc
          internal/corner_grid.cc
          internal/corner_refinement.cc
          internal/half_size.cc
          internal/printed_marker.cc
          internal/point_buckets.cc
          internal/saddle_candidates.cc
          internal/x_junction.cc
  DEPENDS waymark_core waymark_markers waymark_detect opencv_imgproc)

if(WAYMARK_BUILD_TESTS)
  waymark_add_test(boards checkerboard_test.cc)
  waymark_add_test(boards checkerboard_centre_test.cc)
  waymark_add_test(boards charuco_print_test.cc PEERS OpenCVAruco DEPENDS opencv_aruco)
  waymark_add_test(boards checkerboard_detector_test.cc DEPENDS waymark_sim)
  waymark_add_test(boards target_spec_test.cc)
  waymark_add_test(boards grid_print_test.cc)
  waymark_add_test(boards board_detector_test.cc DEPENDS waymark_sim)
  waymark_add_test(boards board_detector_peer_test.cc PEERS OpenCVAruco DEPENDS opencv_aruco)
  waymark_add_test(boards internal/binomial_blur_test.cc DEPENDS opencv_imgproc)
  waymark_add_test(boards internal/half_size_test.cc DEPENDS opencv_imgproc)
  waymark_add_test(boards internal/x_junction_test.cc)
  waymark_add_test(boards internal/corner_refinement_test.cc)
  waymark_add_test(boards checkerboard_detector_photos_test.cc DEPENDS opencv_calib3d opencv_imgcodecs)
endif()
