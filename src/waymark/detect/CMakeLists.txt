waymark_add_module(detect
  SOURCES marker_detector.cc
          internal/blob_necks.cc
          internal/blob_segmentation.cc
          internal/blurred_cells.cc
          internal/cell_decoding.cc
          internal/cell_sampling.cc
          internal/claimed_markers.cc
          internal/contour_hull.cc
          internal/edge_refinement.cc
          internal/grey_levels.cc
          internal/grid_check.cc
          internal/line_fit.cc
          internal/noise.cc
          internal/pattern_refinement.cc
          internal/quad_candidates.cc
          internal/quad_fit.cc
          internal/threshold.cc
  DEPENDS waymark_core waymark_markers opencv_imgproc)

if(WAYMARK_BUILD_TESTS)
  waymark_add_test(detect internal/blob_necks_test.cc)
  waymark_add_test(detect internal/blob_segmentation_test.cc)
  waymark_add_test(detect internal/blurred_cells_test.cc)
  waymark_add_test(detect internal/claimed_markers_test.cc)
  waymark_add_test(detect internal/contour_hull_test.cc)
  waymark_add_test(detect internal/edge_refinement_test.cc DEPENDS opencv_imgproc)
  waymark_add_test(detect internal/line_fit_test.cc)
  waymark_add_test(detect internal/median_of_five_test.cc)
  waymark_add_test(detect internal/threshold_test.cc)
  waymark_add_test(detect marker_detector_ids_test.cc EXHAUSTIVE)
  waymark_add_test(detect marker_detector_cross_family_test.cc EXHAUSTIVE)
  waymark_add_test(detect marker_detector_false_positive_test.cc DEPENDS opencv_imgcodecs)
  waymark_add_test(detect marker_detector_rendered_test.cc DEPENDS waymark_sim)
  waymark_add_test(detect marker_detector_objects_test.cc DEPENDS waymark_sim)
  waymark_add_test(detect marker_detector_charuco_test.cc DEPENDS waymark_sim)
  waymark_add_test(detect marker_detector_rotation_test.cc DEPENDS waymark_sim)
  waymark_add_test(detect marker_detector_options_test.cc)
  waymark_add_test(detect marker_detector_noise_test.cc DEPENDS waymark_sim)
  waymark_add_test(detect marker_detector_shadow_test.cc DEPENDS waymark_sim)
  waymark_add_test(detect marker_detector_occlusion_test.cc DEPENDS waymark_sim)
  waymark_add_test(detect pattern_refinement_test.cc DEPENDS waymark_sim)
endif()
