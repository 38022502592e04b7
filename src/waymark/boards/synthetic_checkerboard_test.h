#pragma once
// Test helper (not installed): renders a checkerboard seen by a pinhole camera with exact
// ground truth, until the sim module's renderer is available. The print is warped at
// `supersampling` times the output resolution and area-averaged down, which anti-aliases the
// edges the way a camera's pixels integrate light.

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include <waymark/boards/checkerboard.h>

namespace waymark::test {

struct BoardView {
  CheckerboardGrid grid{9, 6};
  double square_m = 0.03;
  double margin_squares = 1.0;
  int width = 640;
  int height = 480;
  double focal_px = 600;
  double distance_m = 0.5;  // along the optical axis to the board centre
  Eigen::Vector2d centre_offset_m = Eigen::Vector2d::Zero();  // board centre, x right, y down
  double roll_deg = 0;                                        // in-image rotation of the board
  double tilt_deg = 0;        // rotation of the board about its own vertical axis
  double tilt_axis_deg = 90;  // direction (in the board plane) of the tilt axis
  int supersampling = 4;
};

struct RenderedBoard {
  cv::Mat gray;
  std::vector<Eigen::Vector2d> corners_px;  // ground truth, printed order
};

inline RenderedBoard render_board(const BoardView& view) {
  const Checkerboard board(view.grid, view.square_m);
  const double pi = std::acos(-1.0);
  // Camera from board: face the camera (board y up = camera -y, board z toward the camera),
  // tilt about an in-plane axis, then roll about the optical axis.
  const Eigen::Matrix3d facing = Eigen::Vector3d(1, -1, -1).asDiagonal();
  const Eigen::Vector3d tilt_axis(std::cos(view.tilt_axis_deg * pi / 180),
                                  std::sin(view.tilt_axis_deg * pi / 180), 0);
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(view.roll_deg * pi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      facing * Eigen::AngleAxisd(view.tilt_deg * pi / 180, tilt_axis).toRotationMatrix();
  const Eigen::Vector3d translation(view.centre_offset_m.x(), view.centre_offset_m.y(),
                                    view.distance_m);
  Eigen::Matrix3d camera;
  camera << view.focal_px, 0, 0.5 * (view.width - 1), 0, view.focal_px, 0.5 * (view.height - 1), 0,
      0, 1;
  Eigen::Matrix3d image_from_board;  // board metric (x, y, 1) -> image pixels
  image_from_board << rotation.col(0), rotation.col(1), translation;
  image_from_board = camera * image_from_board;

  RenderedBoard out;
  for (const Eigen::Vector3d& c : board.corners_in_board()) {
    out.corners_px.push_back((image_from_board * Eigen::Vector3d(c.x(), c.y(), 1)).hnormalized());
  }
  // Projected square sides, from each corner to its right and lower neighbours.
  double min_square_px = 1e9, max_square_px = 0;
  for (int row = 0; row < view.grid.rows; ++row) {
    for (int col = 0; col < view.grid.cols; ++col) {
      const Eigen::Vector2d& c = out.corners_px[row * view.grid.cols + col];
      for (const int next : {col + 1 < view.grid.cols ? row * view.grid.cols + col + 1 : -1,
                             row + 1 < view.grid.rows ? (row + 1) * view.grid.cols + col : -1}) {
        if (next < 0) continue;
        const double side = (out.corners_px[next] - c).norm();
        min_square_px = std::min(min_square_px, side);
        max_square_px = std::max(max_square_px, side);
      }
    }
  }
  // Two print pixels per supersampled pixel where the squares are largest.
  const int px_per_square =
      std::clamp(static_cast<int>(std::ceil(2 * max_square_px * view.supersampling)), 16, 256);
  const TargetPrint print = board.print(px_per_square, view.margin_squares);
  Eigen::Matrix3d board_from_print;  // print pixel centres -> board metric
  const double s = print.metres_per_pixel;
  board_from_print << s, 0, print.top_left_in_target_m.x() + 0.5 * s, 0, -s,
      print.top_left_in_target_m.y() - 0.5 * s, 0, 0, 1;
  const double k = view.supersampling;
  Eigen::Matrix3d fine_from_image;  // pixel centres of the supersampled image
  fine_from_image << k, 0, 0.5 * (k - 1), 0, k, 0.5 * (k - 1), 0, 0, 1;
  const Eigen::Matrix3d fine_from_print = fine_from_image * image_from_board * board_from_print;
  cv::Mat h(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) h.at<double>(r, c) = fine_from_print(r, c);
  }
  // Point-sampling a sharp print aliases its edges by up to half a supersampled pixel; a blur
  // of about one supersampled pixel (where the print is shrunk most) band-limits it first.
  // The blur is symmetric about every corner, so it moves none.
  const double print_px_per_fine_px = px_per_square / (min_square_px * view.supersampling);
  cv::Mat band_limited;
  cv::GaussianBlur(print.gray, band_limited, cv::Size(), 0.5 * print_px_per_fine_px);
  cv::Mat fine;
  // The background is a mid grey wall, so the white margin (when not cut) stands out from it.
  cv::warpPerspective(band_limited, fine, h,
                      cv::Size(view.width * view.supersampling, view.height * view.supersampling),
                      cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(110));
  cv::resize(fine, out.gray, cv::Size(view.width, view.height), 0, 0, cv::INTER_AREA);
  return out;
}

// Root-mean-square distance between corresponding points.
inline double rmse_px(const std::vector<Eigen::Vector2d>& a,
                      const std::vector<Eigen::Vector2d>& b) {
  double sum = 0;
  for (std::size_t k = 0; k < a.size(); ++k) sum += (a[k] - b[k]).squaredNorm();
  return std::sqrt(sum / a.size());
}

}  // namespace waymark::test
