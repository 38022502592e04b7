#include <waymark/calib/coverage.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include <waymark/core/error.h>

namespace waymark {

CoverageMap::CoverageMap(const std::vector<CalibrationView>& views, int width_px, int height_px,
                         int cells_across)
    : width_(width_px), height_(height_px) {
  if (width_px < 1 || height_px < 1 || cells_across < 1) {
    throw InvalidArgument("coverage needs a positive image size and cell count, got " +
                          std::to_string(width_px) + "x" + std::to_string(height_px) + " and " +
                          std::to_string(cells_across) + " cells");
  }
  cols_ = cells_across;
  rows_ = std::max(
      1, static_cast<int>(std::lround(cells_across * static_cast<double>(height_px) / width_px)));
  counts_.assign(cols_ * rows_, 0);
  for (const CalibrationView& view : views) {
    for (const Eigen::Vector2d& p : view.corners_px) {
      // Pixel centres are at integers, so the image area is [-0.5, W - 0.5).
      const double u = (p.x() + 0.5) / width_;
      const double v = (p.y() + 0.5) / height_;
      if (!(u >= 0 && u < 1 && v >= 0 && v < 1)) continue;
      const int col = std::min(cols_ - 1, static_cast<int>(u * cols_));
      const int row = std::min(rows_ - 1, static_cast<int>(v * rows_));
      ++counts_[row * cols_ + col];
    }
  }
}

int CoverageMap::covered_cells() const {
  return static_cast<int>(
      std::count_if(counts_.begin(), counts_.end(), [](int n) { return n > 0; }));
}

std::vector<std::string> CoverageMap::empty_image_corners() const {
  std::vector<std::string> empty;
  if (count(0, 0) == 0) empty.push_back("top-left");
  if (count(cols_ - 1, 0) == 0) empty.push_back("top-right");
  if (count(cols_ - 1, rows_ - 1) == 0) empty.push_back("bottom-right");
  if (count(0, rows_ - 1) == 0) empty.push_back("bottom-left");
  return empty;
}

std::string CoverageMap::summary() const {
  std::ostringstream out;
  out << "corners in " << covered_cells() << " of " << cols_ * rows_ << " cells ("
      << std::lround(100 * covered_fraction()) << " %)";
  const std::vector<std::string> empty = empty_image_corners();
  if (empty.empty()) {
    out << "; every image corner reached";
  } else {
    out << "; none near the ";
    for (std::size_t i = 0; i < empty.size(); ++i) out << (i ? ", " : "") << empty[i];
    out << (empty.size() == 1 ? " image corner" : " image corners");
  }
  return out.str();
}

std::vector<std::string> CoverageMap::text_map() const {
  std::vector<std::string> lines;
  for (int row = 0; row < rows_; ++row) {
    std::string line;
    for (int col = 0; col < cols_; ++col) line += count(col, row) > 0 ? '#' : '.';
    lines.push_back(line);
  }
  return lines;
}

cv::Mat CoverageMap::draw(const std::vector<CalibrationView>& views) const {
  cv::Mat image(height_, width_, CV_8UC3, cv::Scalar(40, 40, 40));
  const int most = std::max(1, *std::max_element(counts_.begin(), counts_.end()));
  for (int row = 0; row < rows_; ++row) {
    for (int col = 0; col < cols_; ++col) {
      const cv::Point top_left(col * width_ / cols_, row * height_ / rows_);
      const cv::Point bottom_right((col + 1) * width_ / cols_ - 1, (row + 1) * height_ / rows_ - 1);
      const int n = count(col, row);
      // Brightness grows with the log of the count, so a few corners already show.
      const double level = n == 0 ? 0 : 0.35 + 0.65 * std::log1p(n) / std::log1p(most);
      const cv::Scalar colour = n == 0 ? cv::Scalar(30, 30, 150) : cv::Scalar(30, 255 * level, 30);
      cv::rectangle(image, top_left, bottom_right, colour, cv::FILLED);
      cv::rectangle(image, top_left, bottom_right, cv::Scalar(90, 90, 90), 1);
    }
  }
  // Sub-pixel drawing: 4 fractional bits.
  constexpr int kShift = 4;
  const auto fixed = [](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(std::lround(p.x() * (1 << kShift))),
                     static_cast<int>(std::lround(p.y() * (1 << kShift))));
  };
  for (const CalibrationView& view : views) {
    for (const Eigen::Vector2d& p : view.corners_px) {
      cv::circle(image, fixed(p), 2 << kShift, cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA,
                 kShift);
    }
  }
  return image;
}

}  // namespace waymark
