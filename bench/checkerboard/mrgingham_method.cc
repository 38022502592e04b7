// mrgingham (Dima Kogan's ChESS-based chessboard finder) through its C++ library, with the
// preprocessing its `mrgingham` CLI applies by default, so the numbers are those a user of the
// tool would see: stretch the grey range to 0..255 (cv::normalize NORM_MINMAX), CLAHE with clip
// limit 8 (OpenCV's default 8x8 tiles), a 3x3 box blur (--blur 1), then the finder with an
// adaptive pyramid level (--level -1) and corner refinement on (no --no-refine).

#include <cstdlib>

#include <mrgingham/mrgingham.hh>
#include <opencv2/imgproc.hpp>

#include "method.h"

namespace waymark::bench {
namespace {

// `clahe` is made once per detector, as the CLI makes one per worker thread.
std::optional<Corners> run_mrgingham(const cv::Mat& gray, int gridn, cv::CLAHE& clahe) {
  cv::Mat stretched;
  cv::normalize(gray, stretched, 0, 255, cv::NORM_MINMAX);
  cv::Mat equalized;
  clahe.apply(stretched, equalized);
  cv::blur(equalized, equalized, cv::Size(3, 3));

  std::vector<mrgingham::PointDouble> points;
  signed char* refinement_level = nullptr;  // realloc()ed by mrgingham; ours to free()
  const int level =
      mrgingham::find_chessboard_from_image_array(points, &refinement_level, gridn, equalized, -1);
  std::free(refinement_level);
  if (level < 0) return std::nullopt;
  Corners corners;
  corners.reserve(points.size());
  for (const mrgingham::PointDouble& p : points) corners.emplace_back(p.x, p.y);
  return corners;
}

}  // namespace

Method mrgingham_method() {
  Method method;
  method.name = "mrgingham";
  method.settings =
      "mrgingham 1.22 find_chessboard_from_image_array(level -1, refine on) after the CLI's "
      "preprocessing (normalize, CLAHE clip 8, 3x3 box blur); square NxN grids only";
  method.for_grid = [](const CheckerboardGrid& grid) -> std::optional<DetectFn> {
    if (grid.cols != grid.rows) return std::nullopt;
    const int gridn = grid.cols;
    cv::Ptr<cv::CLAHE> clahe = cv::createCLAHE();
    clahe->setClipLimit(8);
    return DetectFn(
        [gridn, clahe](const cv::Mat& gray) { return run_mrgingham(gray, gridn, *clahe); });
  };
  return method;
}

}  // namespace waymark::bench
