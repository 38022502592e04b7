// The sides of a marker printed close to the edge of a box face: a narrow band of paper, then
// the next face at another grey.
#include <waymark/detect/internal/edge_refinement.h>

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace waymark::internal {
namespace {

struct TagOnFace {
  cv::Mat gray;
  Quad corners_px;  // the black square's, clockwise on screen
};

// A black square of 8 cells (one row of white data cells inside, so it is no plain square) with
// `margin_cells` of paper (grey 200) around it and `beyond_grey` past the paper, drawn 8 times
// finer and shrunk by area (sensor pixels), then blurred by `blur_sigma_px`.
TagOnFace draw_tag_on_face(double cell_px, double angle_rad, Eigen::Vector2d centre,
                           double margin_cells, int beyond_grey, double blur_sigma_px) {
  constexpr int kSize = 200;
  constexpr int kFine = 8;
  const double side = 8 * cell_px;
  auto at = [&](double u, double v) {
    return Eigen::Vector2d(centre.x() + std::cos(angle_rad) * u - std::sin(angle_rad) * v,
                           centre.y() + std::sin(angle_rad) * u + std::cos(angle_rad) * v);
  };
  auto fine = [&](double u, double v) {
    const Eigen::Vector2d p = at(u, v);
    return cv::Point(static_cast<int>(std::lround((p.x() + 0.5) * kFine - 0.5)),
                     static_cast<int>(std::lround((p.y() + 0.5) * kFine - 0.5)));
  };
  cv::Mat big(kSize * kFine, kSize * kFine, CV_8UC1, cv::Scalar(beyond_grey));
  auto rectangle = [&](double u0, double v0, double u1, double v1, int grey) {
    const std::vector<cv::Point> polygon{fine(u0, v0), fine(u1, v0), fine(u1, v1), fine(u0, v1)};
    cv::fillConvexPoly(big, polygon, cv::Scalar(grey));
  };
  const double h = side / 2;
  const double paper = h + margin_cells * cell_px;
  rectangle(-paper, -paper, paper, paper, 200);
  rectangle(-h, -h, h, h, 30);
  rectangle(-h + cell_px, -h + cell_px, h - cell_px, -h + 2 * cell_px, 200);
  TagOnFace tag;
  cv::resize(big, tag.gray, cv::Size(kSize, kSize), 0, 0, cv::INTER_AREA);
  if (blur_sigma_px > 0) cv::GaussianBlur(tag.gray, tag.gray, cv::Size(), blur_sigma_px);
  tag.corners_px = {at(-h, -h), at(h, -h), at(h, h), at(-h, h)};
  return tag;
}

TEST(EdgeRefinement, SidesBeforeANarrowMarginAndTheNextFaceAreFound) {
  // 0.6 cell of paper, then a face of grey 120: the first pass's long profiles reach the face's
  // edge and place the side off by more than the final pass allows; before the final pass
  // measured such a side again about the line its profiles agree on, 11 of these 20 failed.
  for (int i = 0; i < 20; ++i) {
    SCOPED_TRACE(i);
    const TagOnFace tag =
        draw_tag_on_face(6.0 + 0.1 * i, 0.05 * i,
                         Eigen::Vector2d(100.3 + 0.07 * i, 100.6 - 0.05 * i), 0.6, 120, 0.0);
    Quad start = tag.corners_px;
    for (Eigen::Vector2d& corner : start) corner += Eigen::Vector2d(0.4, -0.3);
    const std::optional<Quad> refined = refine_quad(tag.gray, start, true, 8, 1.5);
    ASSERT_TRUE(refined.has_value());
    for (int k = 0; k < 4; ++k) EXPECT_LT(((*refined)[k] - tag.corners_px[k]).norm(), 0.25);
  }
}

TEST(EdgeRefinement, SidesWithWidePaperAreFoundUnderBlur) {
  for (int i = 0; i < 10; ++i) {
    SCOPED_TRACE(i);
    const TagOnFace tag = draw_tag_on_face(6.0 + 0.2 * i, 0.07 * i,
                                           Eigen::Vector2d(99.8 + 0.05 * i, 100.2), 1.0, 60, 0.8);
    Quad start = tag.corners_px;
    for (Eigen::Vector2d& corner : start) corner += Eigen::Vector2d(-0.5, 0.3);
    const std::optional<Quad> refined = refine_quad(tag.gray, start, true, 8, 1.5);
    ASSERT_TRUE(refined.has_value());
    for (int k = 0; k < 4; ++k) EXPECT_LT(((*refined)[k] - tag.corners_px[k]).norm(), 0.25);
  }
}

}  // namespace
}  // namespace waymark::internal
