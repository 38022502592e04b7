#include <waymark/detect/internal/blob_segmentation.h>

#include <algorithm>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace waymark::internal {
namespace {

// A mask of `rows` x `cols` whose pixels are set (255) with probability `density`.
cv::Mat random_mask(int rows, int cols, double density, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution set(density);
  cv::Mat mask(rows, cols, CV_8UC1);
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x) mask.at<std::uint8_t>(y, x) = set(rng) ? 255 : 0;
  }
  return mask;
}

// The cheap bounds a component carries must hold for its traced outer boundary: the area
// measured on it plus half its length (the area inside it less one pixel; 0.5 for an isolated
// pixel) is at most row_span_pixels - 0.5, and the extreme points are pixels of it on its box whose
// hexagon lies within the hull.
void expect_bounds_hold(const cv::Mat& mask, const Blob& blob,
                        const std::vector<cv::Point>& boundary, const std::string& what) {
  const double area = cv::contourArea(boundary) + 0.5 * static_cast<double>(boundary.size());
  EXPECT_LE(area, blob.row_span_pixels - 0.5) << what;
  std::vector<cv::Point> hull;
  cv::convexHull(boundary, hull);
  const std::vector<cv::Point> hexagon(blob.extreme_points.begin(), blob.extreme_points.end());
  EXPECT_LE(cv::contourArea(hexagon), cv::contourArea(hull) + 1e-9) << what;
  for (const cv::Point& p : blob.extreme_points) {
    EXPECT_NE(mask.at<std::uint8_t>(p), 0) << what;
  }
  EXPECT_EQ(blob.extreme_points[0].y, blob.min_y) << what;
  EXPECT_EQ(blob.extreme_points[1].y, blob.min_y) << what;
  EXPECT_EQ(blob.extreme_points[2].x, blob.max_x) << what;
  EXPECT_EQ(blob.extreme_points[3].y, blob.max_y) << what;
  EXPECT_EQ(blob.extreme_points[4].y, blob.max_y) << what;
  EXPECT_EQ(blob.extreme_points[5].x, blob.min_x) << what;
}

// Every blob's boundary must be cv::findContours(RETR_CCOMP, CHAIN_APPROX_NONE)'s, in its order:
// the same points from the same start, and holes exactly where OpenCV has a parent.
void expect_same_as_find_contours(const cv::Mat& mask, const std::string& what) {
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(mask.clone(), contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  const BlobSegmentation segmentation(mask, true, true);
  const std::vector<Blob>& blobs = segmentation.blobs();
  ASSERT_EQ(blobs.size(), contours.size()) << what;
  std::vector<cv::Point> boundary;
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    EXPECT_EQ(blobs[i].is_hole, hierarchy[i][3] >= 0) << what << ", blob " << i;
    segmentation.trace_boundary(blobs[i], boundary);
    ASSERT_EQ(boundary, contours[i]) << what << ", blob " << i;
    EXPECT_EQ(blobs[i].trace_start, contours[i].front()) << what << ", blob " << i;
    if (!blobs[i].is_hole) expect_bounds_hold(mask, blobs[i], boundary, what);
  }
}

// The set components' boxes and sizes must be cv::connectedComponentsWithStats' (8-connected),
// and the holes' those of the 4-connected unset components that do not touch the border.
void expect_same_stats_as_connected_components(const cv::Mat& mask, const std::string& what) {
  struct Stats {
    int min_x, min_y, max_x, max_y, count, row_span;
    bool operator<(const Stats& o) const {
      return std::tie(min_y, min_x, max_y, max_x, count, row_span) <
             std::tie(o.min_y, o.min_x, o.max_y, o.max_x, o.count, o.row_span);
    }
    bool operator==(const Stats& o) const = default;
  };
  auto expected_of = [&](const cv::Mat& image, int connectivity, bool drop_border) {
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(image, labels, stats, centroids, connectivity);
    // Per label and row, the first and last column.
    std::vector<std::vector<cv::Vec2i>> rows(static_cast<std::size_t>(n),
                                             std::vector<cv::Vec2i>(image.rows, {-1, -1}));
    for (int y = 0; y < image.rows; ++y) {
      for (int x = 0; x < image.cols; ++x) {
        cv::Vec2i& r = rows[static_cast<std::size_t>(labels.at<int>(y, x))][y];
        if (r[0] < 0) r[0] = x;
        r[1] = x;
      }
    }
    std::vector<Stats> out;
    for (int label = 1; label < n; ++label) {
      int row_span = 0;
      for (const cv::Vec2i& r : rows[static_cast<std::size_t>(label)]) {
        if (r[0] >= 0) row_span += r[1] - r[0] + 1;
      }
      const int x = stats.at<int>(label, cv::CC_STAT_LEFT);
      const int y = stats.at<int>(label, cv::CC_STAT_TOP);
      const int w = stats.at<int>(label, cv::CC_STAT_WIDTH);
      const int h = stats.at<int>(label, cv::CC_STAT_HEIGHT);
      if (drop_border && (x == 0 || y == 0 || x + w == image.cols || y + h == image.rows)) continue;
      out.push_back({x, y, x + w - 1, y + h - 1, stats.at<int>(label, cv::CC_STAT_AREA), row_span});
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  cv::Mat set = mask != 0;
  cv::Mat unset = mask == 0;
  const std::vector<Stats> expected_components = expected_of(set, 8, false);
  const std::vector<Stats> expected_holes = expected_of(unset, 4, true);
  std::vector<Stats> components;
  std::vector<Stats> holes;
  const BlobSegmentation segmentation(mask, true, true);
  for (const Blob& b : segmentation.blobs()) {
    (b.is_hole ? holes : components)
        .push_back({b.min_x, b.min_y, b.max_x, b.max_y, b.pixel_count, b.row_span_pixels});
  }
  std::sort(components.begin(), components.end());
  std::sort(holes.begin(), holes.end());
  EXPECT_TRUE(components == expected_components) << what;
  EXPECT_TRUE(holes == expected_holes) << what;
}

TEST(BlobSegmentation, MatchesFindContoursOnRandomMasks) {
  // Widths around the 8- and 64-pixel words the rows are read in, and thin images.
  const cv::Size sizes[] = {{1, 1},   {1, 9},   {9, 1},   {7, 5},  {8, 8},
                            {13, 11}, {63, 17}, {64, 12}, {65, 9}, {130, 40}};
  std::uint32_t seed = 1000;
  for (const cv::Size& size : sizes) {
    for (double density : {0.1, 0.35, 0.5, 0.65, 0.9}) {
      const cv::Mat mask = random_mask(size.height, size.width, density, ++seed);
      const std::string what = std::to_string(size.width) + "x" + std::to_string(size.height) +
                               " density " + std::to_string(density);
      expect_same_as_find_contours(mask, what);
      expect_same_stats_as_connected_components(mask, what);
    }
  }
}

TEST(BlobSegmentation, MatchesFindContoursOnNestedHoles) {
  // A ring holding a ring holding a dot: holes inside holes, and two holes in one blob.
  cv::Mat mask(60, 70, CV_8UC1, cv::Scalar(0));
  cv::rectangle(mask, cv::Rect(2, 2, 50, 50), cv::Scalar(255), 3);
  cv::rectangle(mask, cv::Rect(10, 10, 30, 30), cv::Scalar(255), 2);
  cv::rectangle(mask, cv::Rect(20, 20, 5, 5), cv::Scalar(255), cv::FILLED);
  cv::rectangle(mask, cv::Rect(55, 5, 12, 30), cv::Scalar(255), cv::FILLED);
  cv::rectangle(mask, cv::Rect(57, 8, 3, 3), cv::Scalar(0), cv::FILLED);
  cv::rectangle(mask, cv::Rect(61, 20, 4, 6), cv::Scalar(0), cv::FILLED);
  expect_same_as_find_contours(mask, "nested");
  expect_same_stats_as_connected_components(mask, "nested");
  int holes = 0;
  const BlobSegmentation segmentation(mask, true, true);
  for (const Blob& b : segmentation.blobs()) holes += b.is_hole ? 1 : 0;
  EXPECT_EQ(holes, 4);  // the two rings' insides and the two holes of the filled bar
}

TEST(BlobSegmentation, BlobsTouchingTheBorderAreClosedAndHaveNoOutsideHole) {
  // Set along all four edges with an unset centre: one component whose hole is the centre; the
  // unset corner region outside is not a hole.
  cv::Mat mask(20, 30, CV_8UC1, cv::Scalar(255));
  cv::rectangle(mask, cv::Rect(3, 3, 24, 14), cv::Scalar(0), cv::FILLED);
  mask.at<std::uint8_t>(0, 29) = 0;
  expect_same_as_find_contours(mask, "frame");
  const BlobSegmentation segmentation(mask, true, true);
  ASSERT_EQ(segmentation.blobs().size(), 2u);
  EXPECT_FALSE(segmentation.blobs()[0].is_hole);
  EXPECT_TRUE(segmentation.blobs()[1].is_hole);
  EXPECT_EQ(segmentation.blobs()[1].min_x, 3);
  EXPECT_EQ(segmentation.blobs()[1].max_x, 26);
  // A fully set image is one component and no hole.
  const cv::Mat full(5, 9, CV_8UC1, cv::Scalar(255));
  expect_same_as_find_contours(full, "full");
  ASSERT_EQ(BlobSegmentation(full, true, true).blobs().size(), 1u);
}

TEST(BlobSegmentation, OnePixelImages) {
  const cv::Mat set(1, 1, CV_8UC1, cv::Scalar(255));
  const BlobSegmentation one(set, true, true);
  ASSERT_EQ(one.blobs().size(), 1u);
  std::vector<cv::Point> boundary;
  one.trace_boundary(one.blobs()[0], boundary);
  EXPECT_EQ(boundary, std::vector<cv::Point>{cv::Point(0, 0)});
  EXPECT_EQ(one.blobs()[0].pixel_count, 1);
  const cv::Mat unset(1, 1, CV_8UC1, cv::Scalar(0));
  EXPECT_TRUE(BlobSegmentation(unset, true, true).blobs().empty());
}

TEST(BlobSegmentation, AnyStrideAndAnyNonzeroValue) {
  // A view into a wider image (row stride != width) whose set pixels have assorted values gives
  // the blobs of its 0/255 copy.
  const cv::Mat big = random_mask(40, 90, 0.45, 77);
  const cv::Mat view = big(cv::Rect(5, 3, 71, 30));
  ASSERT_FALSE(view.isContinuous());
  cv::Mat valued = big.clone();
  std::mt19937 rng(78);
  for (int y = 0; y < valued.rows; ++y) {
    for (int x = 0; x < valued.cols; ++x) {
      std::uint8_t& v = valued.at<std::uint8_t>(y, x);
      if (v != 0) v = static_cast<std::uint8_t>(1 + rng() % 255);
    }
  }
  const cv::Mat valued_view = valued(cv::Rect(5, 3, 71, 30));
  const BlobSegmentation reference(view.clone(), true, true);
  for (const cv::Mat* mask : {&view, &valued_view}) {
    const BlobSegmentation segmentation(*mask, true, true);
    ASSERT_EQ(segmentation.blobs().size(), reference.blobs().size());
    std::vector<cv::Point> a;
    std::vector<cv::Point> b;
    for (std::size_t i = 0; i < reference.blobs().size(); ++i) {
      EXPECT_EQ(segmentation.blobs()[i].trace_start, reference.blobs()[i].trace_start);
      segmentation.trace_boundary(segmentation.blobs()[i], a);
      reference.trace_boundary(reference.blobs()[i], b);
      EXPECT_EQ(a, b);
    }
  }
  expect_same_as_find_contours(view, "view");
}

// A trace cut short at max_points is the whole trace's first max_points + 1 points; a border of
// max_points or fewer is traced whole.
TEST(BlobSegmentation, TraceCutShortIsTheStartOfTheWholeTrace) {
  const cv::Mat mask = random_mask(60, 80, 0.55, 31);
  const BlobSegmentation segmentation(mask, true, true);
  std::vector<cv::Point> whole;
  std::vector<cv::Point> cut;
  int cut_short = 0;
  for (const Blob& blob : segmentation.blobs()) {
    segmentation.trace_boundary(blob, whole);
    for (const std::size_t max_points : {std::size_t{1}, std::size_t{7}, std::size_t{100}}) {
      segmentation.trace_boundary(blob, cut, max_points);
      if (whole.size() <= max_points) {
        EXPECT_EQ(cut, whole);
      } else {
        ++cut_short;
        ASSERT_EQ(cut.size(), max_points + 1);
        EXPECT_TRUE(std::equal(cut.begin(), cut.end(), whole.begin()));
      }
    }
  }
  EXPECT_GT(cut_short, 10);
}

TEST(BlobSegmentation, GivesOnlyWhatIsAskedForInTheSameOrder) {
  const cv::Mat mask = random_mask(50, 70, 0.5, 99);
  const std::vector<Blob> both = BlobSegmentation(mask, true, true).blobs();
  std::vector<cv::Point> components;
  std::vector<cv::Point> holes;
  for (const Blob& b : both) (b.is_hole ? holes : components).push_back(b.trace_start);
  ASSERT_FALSE(components.empty());
  ASSERT_FALSE(holes.empty());
  std::vector<cv::Point> only_components;
  const BlobSegmentation components_only(mask, true, false);
  for (const Blob& b : components_only.blobs()) {
    EXPECT_FALSE(b.is_hole);
    only_components.push_back(b.trace_start);
  }
  std::vector<cv::Point> only_holes;
  const BlobSegmentation holes_only(mask, false, true);
  for (const Blob& b : holes_only.blobs()) {
    EXPECT_TRUE(b.is_hole);
    only_holes.push_back(b.trace_start);
  }
  EXPECT_EQ(only_components, components);
  EXPECT_EQ(only_holes, holes);
  EXPECT_TRUE(BlobSegmentation(mask, false, false).blobs().empty());
}

}  // namespace
}  // namespace waymark::internal
