#pragma once
// One least-squares fit of a camera to views of a planar target: cv::calibrateCamera
// (Zhang, "A flexible new technique for camera calibration", PAMI 2000, refined by
// Levenberg-Marquardt over intrinsics and every view's pose), in waymark's types.

#include <string>
#include <vector>

#include <Eigen/Core>

#include <waymark/calib/calibration_view.h>
#include <waymark/calib/distortion_model.h>
#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>

namespace waymark {

// One standard deviation of each intrinsic parameter, from the fit's covariance: the inverse
// of J^T J scaled by the residual variance (OpenCV's stdDeviationsIntrinsics, with the residual
// variance of OpenCV before 4.7 corrected: it overstated every deviation by ~sqrt(2)). Parameters
// the model does not estimate are 0. Like every such estimate it assumes the model is right and the
// corner errors independent; systematic errors (a board that is not flat, the wrong square
// size) do not show in it.
struct IntrinsicsStdDev {
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
  Distortion distortion;
};

struct ViewFit {
  int view_index = 0;  // index into the views given to the calibration
  std::string source;
  double rms_px = 0;  // RMS distance between detected and reprojected corners
  Rigid3 camera_from_board;
};

struct CameraFit {
  Camera camera;
  DistortionModel model = DistortionModel::kK1K2P1P2K3;
  double rms_px = 0;           // RMS over all corners of all views
  std::vector<ViewFit> views;  // one per view fitted, in the order given
  IntrinsicsStdDev std_dev;
};

// Fits intrinsics (fx, fy, cx, cy and the model's coefficients) and one pose per view.
// `view_indices` name the views of `views` to use (all when empty). Each view's corners_px and
// corners_in_board_m pair up one to one; views may hold different points (parts of a board).
// Throws InvalidArgument for a view whose two lists differ in length or that has fewer than 4
// points (the least that fixes its pose), and CalibrationError when OpenCV cannot fit
// (degenerate views, e.g. all fronto-parallel from the same place) or the result is not a
// valid camera.
CameraFit fit_camera(const std::vector<CalibrationView>& views,
                     const std::vector<int>& view_indices, int width_px, int height_px,
                     DistortionModel model);

}  // namespace waymark
