waymark_add_module(maps
  SOURCES map_pose.cc marker_map.cc marker_map_file.cc
  DEPENDS waymark_pose waymark_detect waymark_io waymark_markers waymark_core opencv_calib3d
          yaml-cpp)
if(WAYMARK_BUILD_TESTS)
  waymark_add_test(maps marker_map_file_test.cc)
  # On rendered scenes of the example map (tests may use any module).
  waymark_add_test(maps map_pose_test.cc DEPENDS waymark_sim)
endif()
