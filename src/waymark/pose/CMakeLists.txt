waymark_add_module(pose
  SOURCES planar_pose.cc
  DEPENDS waymark_core opencv_calib3d)
if(WAYMARK_BUILD_TESTS)
  waymark_add_test(pose planar_pose_test.cc)
endif()
if(WAYMARK_BUILD_TESTS)
  # End to end on the shared synthetic generator (tests may use any module).
  waymark_add_test(pose checkerboard_round_trip_test.cc DEPENDS waymark_sim waymark_boards)
endif()
