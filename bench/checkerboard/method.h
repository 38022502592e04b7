#pragma once
// A checkerboard finder under test, wrapped so the harness treats waymark and every peer alike:
// one grayscale frame in, the inner corners out (or nothing).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <waymark/boards/checkerboard.h>

namespace waymark::bench {

// All cols*rows inner corners in pixels ((0,0) = centre of the top-left pixel), row by row in
// whatever lattice order the method reports (the scorer resolves it to the truth's order), or
// nullopt when the method found no board.
using Corners = std::vector<Eigen::Vector2d>;
using DetectFn = std::function<std::optional<Corners>(const cv::Mat& gray)>;

struct Method {
  std::string name;      // short column name in the report, e.g. "opencv_classic"
  std::string settings;  // the flags and parameters used, printed in the report
  // The detector for one grid, or nullopt when the method cannot look for that grid (mrgingham
  // finds square NxN grids only). The returned function is what the harness times, so it must
  // include every step the method needs (preprocessing, refinement).
  std::function<std::optional<DetectFn>(const CheckerboardGrid& grid)> for_grid;
};

// cv::findChessboardCorners (CALIB_CB_ADAPTIVE_THRESH | CALIB_CB_NORMALIZE_IMAGE, OpenCV's
// default flags, plus CALIB_CB_FAST_CHECK when `fast_check`) followed by cv::cornerSubPix.
Method opencv_classic_method(bool fast_check);
// cv::findChessboardCornersSB with CALIB_CB_NORMALIZE_IMAGE | CALIB_CB_EXHAUSTIVE |
// CALIB_CB_ACCURACY.
Method opencv_sb_method();
// mrgingham::find_chessboard_from_image_array with the preprocessing of the mrgingham CLI.
Method mrgingham_method();
// waymark::CheckerboardDetector with default options.
Method waymark_method();

}  // namespace waymark::bench
