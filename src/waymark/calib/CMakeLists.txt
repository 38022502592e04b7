waymark_add_module(calib
  SOURCES
    advice.cc
    calibrate_images.cc
    calibration.cc
    calibration_files.cc
    calibration_report.cc
    calibration_target.cc
    calibration_view.cc
    camera_fit.cc
    check_calibration.cc
    check_report.cc
    coverage.cc
    distortion_model.cc
    outlier_rejection.cc
    sharpness.cc
    view_detection.cc
  DEPENDS waymark_pose waymark_boards waymark_io waymark_core opencv_calib3d opencv_imgproc
          opencv_imgcodecs nlohmann_json::nlohmann_json)
if(WAYMARK_BUILD_TESTS)
  waymark_add_test(calib camera_fit_test.cc)
  waymark_add_test(calib calibrate_images_test.cc DEPENDS waymark_sim)
  waymark_add_test(calib calibration_charuco_test.cc DEPENDS waymark_sim)
  waymark_add_test(calib calibration_photos_test.cc)
  waymark_add_test(calib calibration_files_test.cc)
  waymark_add_test(calib calibration_test.cc)
  waymark_add_test(calib advice_test.cc)
  waymark_add_test(calib coverage_test.cc)
  waymark_add_test(calib sharpness_test.cc DEPENDS waymark_sim)
endif()
