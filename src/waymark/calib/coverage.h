#pragma once
// Which parts of the image the calibration views put board corners in. The distortion model is
// only known where corners were seen: a lens calibrated from views in the middle of the image
// extrapolates, often badly, toward the edges and corners.

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <waymark/calib/camera_fit.h>

namespace waymark {

class CoverageMap {
 public:
  // Counts the corners of `views` in a grid of `cells_across` cells across the image and as
  // many square-ish cells down as the aspect ratio gives (8 across: 8x6 at 640x480, 8x5 at
  // 1280x720). Corners outside the image are ignored. Throws InvalidArgument for a size or
  // cell count below 1.
  CoverageMap(const std::vector<CalibrationView>& views, int width_px, int height_px,
              int cells_across = 8);

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  int width_px() const { return width_; }
  int height_px() const { return height_; }
  // Corners in cell (col, row); row 0 is the top of the image.
  int count(int col, int row) const { return counts_[row * cols_ + col]; }
  int covered_cells() const;
  double covered_fraction() const { return covered_cells() / static_cast<double>(cols_ * rows_); }
  // The image's corner cells without any board corner, by name ("top-left", "top-right",
  // "bottom-right", "bottom-left").
  std::vector<std::string> empty_image_corners() const;

  // One line: "corners in 30 of 48 cells (62 %); none near the top-left, bottom-right image
  // corners".
  std::string summary() const;
  // The grid as text, one line per row: '#' for a cell with corners, '.' for an empty one.
  std::vector<std::string> text_map() const;
  // A picture of the image area (BGR, image size): empty cells red, covered cells green
  // (brighter with more corners), every view's corners drawn on top as white dots.
  cv::Mat draw(const std::vector<CalibrationView>& views) const;

 private:
  int cols_ = 0, rows_ = 0, width_ = 0, height_ = 0;
  std::vector<int> counts_;
};

}  // namespace waymark
