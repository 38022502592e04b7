waymark_add_module(pose
  SOURCES planar_pose.cc
  DEPENDS waymark_core opencv_calib3d)
if(WAYMARK_BUILD_TESTS)
  waymark_add_test(pose planar_pose_test.cc)
endif()
