waymark_add_module(sim
  SOURCES
    board_file.cc
    ground_truth_json.cc
    internal/background.cc
    internal/image_effects.cc
    internal/pixel_sampler.cc
    internal/placed_target.cc
    internal/ray_grid.cc
    internal/view_geometry.cc
    internal/view_randomness.cc
    renderer.cc
    scene.cc
    scene_file.cc
    checkerboard_views.cc
    marker_views.cc
    charuco_views.cc
    charuco_calibration_views.cc
    marker_object_views.cc
    target_print_from_spec.cc
  DEPENDS waymark_boards waymark_markers waymark_io waymark_core opencv_imgproc opencv_imgcodecs
          yaml-cpp nlohmann_json::nlohmann_json)
if(WAYMARK_BUILD_TESTS)
  waymark_add_test(sim renderer_test.cc)
  waymark_add_test(sim ray_grid_test.cc)
  waymark_add_test(sim scene_file_test.cc)
  waymark_add_test(sim board_file_test.cc)
  waymark_add_test(sim marker_views_test.cc)
  waymark_add_test(sim charuco_views_test.cc)
  waymark_add_test(sim marker_object_views_test.cc)
endif()
