// Section 1: ChArUco corners on rendered partly visible boards, per method on the same views.

#include <cmath>
#include <memory>
#include <vector>

#include "charuco_methods.h"
#include "sections.h"
#include "statistics.h"

namespace waymark::bench {
namespace {

// A reported corner this far from the truth is at the wrong place (a wrong id or a junction
// of a neighbouring square): counted apart and left out of the error statistics, which would
// otherwise measure the few gross errors rather than the accuracy.
constexpr double kWrongPx = 1.0;

struct Tally {
  int views = 0;
  int corners_in_image = 0;
  int found = 0;
  int wrong = 0;             // reported where no corner is (> kWrongPx from it, or off the image)
  int views_with_fewer = 0;  // views where this method found fewer corners than waymark
  std::vector<double> errors_px;
  std::vector<double> times_ms;
};

int view_count(Mode mode) {
  switch (mode) {
    case Mode::kSmoke:
      return 2;
    case Mode::kQuick:
      return 20;
    case Mode::kFull:
      return 100;
  }
  return 100;
}

}  // namespace

nlohmann::json run_corners(Mode mode, std::uint64_t seed, int repeats, std::ostream& out) {
  const CharucoCalibrationViewSpec spec = bench_view_spec();
  std::vector<std::unique_ptr<CharucoMethod>> methods;
  methods.push_back(waymark_charuco_method(spec.board));
  for (const OpenCvCorners corners :
       {OpenCvCorners::kAsReturned, OpenCvCorners::kHalfPixelCorrected,
        OpenCvCorners::kCornerSubPix}) {
    methods.push_back(opencv_charuco_method(spec.board, corners));
  }
  std::vector<Tally> tallies(methods.size());
  int partial_views = 0;
  const int views = view_count(mode);
  for (int v = 0; v < views; ++v) {
    const CharucoCalibrationView view = random_charuco_calibration_view(spec, seed + 1000 + v);
    partial_views += view.partial ? 1 : 0;
    std::size_t waymark_found = 0;
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const CharucoCorners corners = methods[m]->detect(view.rendered.gray, repeats);
      Tally& t = tallies[m];
      ++t.views;
      t.corners_in_image += view.corners_in_image;
      t.times_ms.push_back(corners.ms);
      if (m == 0) waymark_found = corners.px_by_id.size();
      if (corners.px_by_id.size() < waymark_found) ++t.views_with_fewer;
      for (const auto& [id, px] : corners.px_by_id) {
        const auto& truth = view.corners_px.at(id);
        const double error = truth ? (px - *truth).norm() : INFINITY;
        if (error > kWrongPx) {
          ++t.wrong;
          continue;
        }
        ++t.found;
        t.errors_px.push_back(error);
      }
    }
  }

  out << "## ChArUco corners on partly visible boards\n\n"
      << views << " views of charuco:9x6:30mm:22.5mm:aruco_6x6_250 at 1280x720 (barrel lens, "
      << "blur 0.6 px, noise 2 grey levels), " << partial_views
      << " of them with part of the board out of the image. Found: corners within " << kWrongPx
      << " px of a true corner in the image; wrong: the others. Error: distance to the "
         "renderer's truth. Time: median per view, single-threaded.\n\n"
      << "| method | corners in image | found | found % | wrong | views with fewer than "
         "waymark | median error px | RMS error px | p95 error px | median ms | time / "
         "waymark's |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  nlohmann::json cells = nlohmann::json::array();
  const double waymark_ms = median(tallies[0].times_ms);
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const Tally& t = tallies[m];
    double squares = 0;
    for (const double e : t.errors_px) squares += e * e;
    const double rms = t.errors_px.empty() ? NAN : std::sqrt(squares / t.errors_px.size());
    const double median_error = t.errors_px.empty() ? NAN : median(t.errors_px);
    const double p95 = quantile(t.errors_px, 0.95);
    const double ms = median(t.times_ms);
    out << "| " << methods[m]->name() << " | " << t.corners_in_image << " | " << t.found << " | "
        << fixed(100.0 * t.found / t.corners_in_image, 1) << " | " << t.wrong << " | "
        << t.views_with_fewer << " | " << fixed(median_error, 4) << " | " << fixed(rms, 4) << " | "
        << fixed(p95, 4) << " | " << fixed(ms, 2) << " | " << fixed(ms / waymark_ms, 2) << " |\n";
    cells.push_back({{"method", methods[m]->name()},
                     {"views", t.views},
                     {"corners_in_image", t.corners_in_image},
                     {"found", t.found},
                     {"wrong", t.wrong},
                     {"views_with_fewer_than_waymark", t.views_with_fewer},
                     {"median_error_px", median_error},
                     {"rms_error_px", rms},
                     {"p95_error_px", p95},
                     {"median_ms", ms}});
  }
  out << "\n";
  return cells;
}

}  // namespace waymark::bench
