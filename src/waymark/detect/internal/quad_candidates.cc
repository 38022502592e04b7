#include <waymark/detect/internal/quad_candidates.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include <waymark/detect/internal/threshold.h>

namespace waymark::internal {
namespace {

// A blob's area over its convex hull's: a square is 1; an occluder biting a tenth of the border
// leaves well above this, while rings, letters and clutter fall below.
constexpr double kMinSolidity = 0.8;

}  // namespace

std::vector<QuadCandidate> find_quad_candidates(const cv::Mat& gray, const QuadSearch& search) {
  const cv::Mat mask = dark_mask(gray, search.min_contrast_grey);
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(mask, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);

  const double scale = search.decimation;
  const double min_side = search.min_side_px / scale;
  const double max_perimeter = 2.0 * (gray.cols + gray.rows);
  std::vector<QuadCandidate> candidates;
  for (std::size_t i = 0; i < contours.size(); ++i) {
    // RETR_CCOMP: top-level contours (no parent) are outer boundaries of dark blobs, the others
    // boundaries of light holes inside them.
    const bool is_outer = hierarchy[i][3] < 0;
    if (is_outer ? !search.want_dark_inside : !search.want_light_inside) continue;
    const std::vector<cv::Point>& contour = contours[i];
    const double perimeter = static_cast<double>(contour.size());
    if (perimeter < 4 * min_side - 4 || perimeter > max_perimeter) continue;
    const cv::Rect box = cv::boundingRect(contour);
    if (box.width < min_side - 1 || box.height < min_side - 1) continue;
    // The traced boundary runs along pixel centres, so its area misses about half a pixel all
    // round; add it back before comparing with the hull.
    const double area = std::abs(cv::contourArea(contour)) + 0.5 * perimeter;
    if (area < 0.25 * box.area()) continue;
    std::vector<cv::Point> hull;
    cv::convexHull(contour, hull);
    const double hull_area = cv::contourArea(hull) + 0.5 * perimeter;
    if (area < kMinSolidity * hull_area) continue;

    std::optional<Quad> quad = fit_quad(contour, std::max(2.0, min_side - 1));
    if (!quad) continue;
    QuadCandidate candidate;
    candidate.dark_inside = is_outer;
    // The boundary pixels are the dark ones: the edge lies half a pixel further toward the light
    // side (outward for a dark square, inward for a light hole).
    const Eigen::Vector2d centre = 0.25 * ((*quad)[0] + (*quad)[1] + (*quad)[2] + (*quad)[3]);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d away = ((*quad)[k] - centre).normalized();
      // Moving each side by 0.5 px moves a corner of a right angle by 0.5 * sqrt(2) px.
      const Eigen::Vector2d shifted =
          (*quad)[k] + (is_outer ? 1.0 : -1.0) * 0.5 * std::sqrt(2.0) * away;
      candidate.corners_px[k] =
          (shifted + Eigen::Vector2d(0.5, 0.5)) * scale - Eigen::Vector2d(0.5, 0.5);
    }
    candidates.push_back(candidate);
  }
  return candidates;
}

}  // namespace waymark::internal
