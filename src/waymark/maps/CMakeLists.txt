waymark_add_module(maps
  SOURCES map_builder.cc map_pose.cc marker_map.cc marker_map_file.cc
          internal/map_build_problem.cc internal/map_bundle_adjustment.cc
          internal/map_initialisation.cc
  # Ceres: the bundle adjustment of map building (internal/map_bundle_adjustment.cc); no other
  # module links it.
  DEPENDS waymark_pose waymark_detect waymark_io waymark_markers waymark_core opencv_calib3d
          yaml-cpp Ceres::ceres)
if(WAYMARK_BUILD_TESTS)
  waymark_add_test(maps marker_map_file_test.cc)
  # On rendered scenes of the example map (tests may use any module).
  waymark_add_test(maps map_pose_test.cc DEPENDS waymark_sim)
  # Rendered photos of two walls of markers (tests may use any module).
  waymark_add_test(maps map_builder_test.cc DEPENDS waymark_sim)
  waymark_add_test(maps internal/map_initialisation_test.cc)
endif()
