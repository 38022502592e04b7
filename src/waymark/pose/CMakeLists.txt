waymark_add_module(pose
  SOURCES board_pose.cc marker_pose.cc planar_pose.cc pose_covariance.cc
  DEPENDS waymark_core waymark_markers waymark_boards opencv_calib3d)
if(WAYMARK_BUILD_TESTS)
  waymark_add_test(pose planar_pose_test.cc)
  waymark_add_test(pose pose_covariance_test.cc)
  waymark_add_test(pose marker_pose_test.cc)
  # End to end on the shared synthetic generator (tests may use any module).
  waymark_add_test(pose checkerboard_round_trip_test.cc DEPENDS waymark_sim waymark_boards)
  waymark_add_test(pose marker_round_trip_test.cc DEPENDS waymark_sim waymark_detect)
  waymark_add_test(pose board_round_trip_test.cc DEPENDS waymark_sim)
endif()
