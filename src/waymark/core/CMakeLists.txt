waymark_add_module(core
  SOURCES camera.cc homography.cc rigid3.cc units.cc
  DEPENDS Eigen3::Eigen opencv_core)
if(WAYMARK_BUILD_TESTS)
  waymark_add_test(core bilinear_test.cc)
  waymark_add_test(core camera_test.cc DEPENDS opencv_calib3d)
  waymark_add_test(core homography_test.cc DEPENDS opencv_imgproc)
  waymark_add_test(core plane_geometry_test.cc)
  waymark_add_test(core rigid3_test.cc DEPENDS opencv_calib3d)
  waymark_add_test(core statistics_test.cc)
  waymark_add_test(core units_test.cc)
endif()
