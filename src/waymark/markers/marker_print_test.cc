#include <waymark/markers/marker_print.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/core/error.h>
#include <waymark/markers/code_lookup.h>
#include <waymark/markers/marker_geometry.h>

namespace waymark {
namespace {

// Reads the code of a print with one pixel per cell whose printed square starts at pixel
// (offset, offset), assuming the marker is upright.
std::uint64_t read_print(const MarkerFamily& family, const cv::Mat& gray, int offset) {
  return family.read_code([&](MarkerCell cell) {
    return gray.at<std::uint8_t>(offset + cell.y, offset + cell.x) > 127;
  });
}

// Ids to render: all of them, or every step-th for the three families of over 40000 codes.
int id_step(const MarkerFamily& family) { return family.code_count() > 5000 ? 8 : 1; }

TEST(PrintMarker, EveryIdReadsBackAsItself) {
  for (const std::string_view name : marker_family_names()) {
    const MarkerFamily& family = marker_family(name);
    const CodeLookup lookup(family, 0);
    for (int id = 0; id < family.code_count(); id += id_step(family)) {
      const TargetPrint print = print_marker(family, id, 0.05, 1, 0.0);
      ASSERT_EQ(print.gray.rows, family.grid_cells());
      const std::optional<CodeMatch> match = lookup.find(read_print(family, print.gray, 0));
      ASSERT_TRUE(match.has_value()) << name << " id " << id;
      EXPECT_EQ(match->id, id) << name;
      EXPECT_EQ(match->rotation, 0) << name << " id " << id;
    }
  }
}

// A point given in pixel-edge coordinates ((0, 0) = outer top-left corner of pixel (0, 0)) of a
// square image of side `size`, after cv::ROTATE_90_COUNTERCLOCKWISE.
Eigen::Vector2d turn_point(const Eigen::Vector2d& p, int size) { return {p.y(), size - p.x()}; }

TEST(PrintMarker, QuarterTurnsDecodeWithConsistentCorners) {
  for (const std::string_view name : marker_family_names()) {
    const MarkerFamily& family = marker_family(name);
    const CodeLookup lookup(family, 0);
    for (int id = 0; id < family.code_count(); id += std::max(1, family.code_count() / 40)) {
      // aruco_original 1023 looks the same after a half turn (dictionaries README).
      if (name == "aruco_original" && id == 1023) continue;
      const TargetPrint print = print_marker(family, id, 0.05, 1, 1.0);
      const int size = print.gray.cols;
      std::array<Eigen::Vector2d, 4> corners_px;  // the marker's own TL, TR, BR, BL
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3d& p = print.keypoints_in_target[static_cast<std::size_t>(k)];
        corners_px[k] = Eigen::Vector2d((p.x() - print.top_left_in_target_m.x()),
                                        (print.top_left_in_target_m.y() - p.y())) /
                        print.metres_per_pixel;
      }
      // The square as a detector sees it in any turn: TL, TR, BR, BL on screen.
      const double lo = 1.0;
      const double hi = size - 1.0;
      const std::array<Eigen::Vector2d, 4> quad = {Eigen::Vector2d(lo, lo), Eigen::Vector2d(hi, lo),
                                                   Eigen::Vector2d(hi, hi),
                                                   Eigen::Vector2d(lo, hi)};
      cv::Mat turned = print.gray.clone();
      for (int r = 0; r < 4; ++r) {
        const std::optional<CodeMatch> match = lookup.find(read_print(family, turned, 1));
        ASSERT_TRUE(match.has_value()) << name << " id " << id << " turn " << r;
        EXPECT_EQ(match->id, id);
        EXPECT_EQ(match->rotation, r) << name << " id " << id;
        const std::array<Eigen::Vector2d, 4> ordered = marker_corners_from_quad(quad, r);
        for (int k = 0; k < 4; ++k) {
          EXPECT_NEAR((ordered[k] - corners_px[k]).norm(), 0.0, 1e-9) << name << " corner " << k;
        }
        cv::rotate(turned, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
        for (Eigen::Vector2d& corner : corners_px) corner = turn_point(corner, size);
      }
    }
  }
}

// The ArUco rendering rule of the dictionaries README, with n x n data bits and a 1-cell border:
// img[1 + y][1 + x] = 255 * bit(x, y), bit(x, y) = (code >> (n*n - 1 - (y*n + x))) & 1.
cv::Mat aruco_rule(std::uint64_t code, int n) {
  cv::Mat img(n + 2, n + 2, CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      img.at<std::uint8_t>(1 + y, 1 + x) = ((code >> (n * n - 1 - (y * n + x))) & 1) ? 255 : 0;
    }
  }
  return img;
}

// The AprilTag rendering rule of the dictionaries README (libapriltag's apriltag_to_image).
cv::Mat apriltag_rule(std::uint64_t code, int total_width, int width_at_border,
                      bool reversed_border, const std::vector<int>& bit_x,
                      const std::vector<int>& bit_y) {
  const int nbits = static_cast<int>(bit_x.size());
  const int wb = width_at_border + (reversed_border ? 0 : 2);
  const int o = (total_width - wb) / 2;
  cv::Mat img(total_width, total_width, CV_8UC1, cv::Scalar(0));
  for (int i = 0; i < wb; ++i) {
    img.at<std::uint8_t>(o, o + i) = img.at<std::uint8_t>(o + wb - 1, o + i) = 255;
    img.at<std::uint8_t>(o + i, o) = img.at<std::uint8_t>(o + i, o + wb - 1) = 255;
  }
  const int s = (total_width - width_at_border) / 2;
  for (int i = 0; i < nbits; ++i) {
    img.at<std::uint8_t>(bit_y[i] + s, bit_x[i] + s) = ((code >> (nbits - 1 - i)) & 1) ? 255 : 0;
  }
  return img;
}

void expect_same_pixels(const cv::Mat& a, const cv::Mat& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(cv::countNonZero(a != b), 0);
}

TEST(PrintMarker, Aruco6x6MatchesTheRenderingRule) {
  const MarkerFamily& family = marker_family("aruco_6x6_250");
  // Codes typed from DICT_6X6_250.json.
  expect_same_pixels(print_marker(family, 0, 0.05, 1, 0.0).gray, aruco_rule(0x1e3dd82a6, 6));
  expect_same_pixels(print_marker(family, 249, 0.05, 1, 0.0).gray, aruco_rule(0x703d38a60, 6));
  // Larger cells and a quiet zone: the same cells, scaled and framed in white.
  cv::Mat expected;
  cv::resize(aruco_rule(0x703d38a60, 6), expected, {}, 3, 3, cv::INTER_NEAREST);
  cv::copyMakeBorder(expected, expected, 6, 6, 6, 6, cv::BORDER_CONSTANT, cv::Scalar(255));
  expect_same_pixels(print_marker(family, 249, 0.05, 3, 2.0).gray, expected);
}

TEST(PrintMarker, AprilTag36h11MatchesTheRenderingRule) {
  // Layout and codes typed from tag36h11.json; total_width 10 whose white ring is the quiet zone.
  const std::vector<int> bit_x = {1, 2, 3, 4, 5, 2, 3, 4, 3, 6, 6, 6, 6, 6, 5, 5, 5, 4,
                                  6, 5, 4, 3, 2, 5, 4, 3, 4, 1, 1, 1, 1, 1, 2, 2, 2, 3};
  const std::vector<int> bit_y = {1, 1, 1, 1, 1, 2, 2, 2, 3, 1, 2, 3, 4, 5, 2, 3, 4, 3,
                                  6, 6, 6, 6, 6, 5, 5, 5, 4, 6, 5, 4, 3, 2, 5, 4, 3, 4};
  const MarkerFamily& family = marker_family("apriltag_36h11");
  expect_same_pixels(print_marker(family, 1, 0.05, 1, 1.0).gray,
                     apriltag_rule(0xdda664ca7, 10, 8, false, bit_x, bit_y));
  expect_same_pixels(print_marker(family, 586, 0.05, 1, 1.0).gray,
                     apriltag_rule(0xe8b772fe0, 10, 8, false, bit_x, bit_y));
}

TEST(PrintMarker, AprilTag41h12MatchesTheRenderingRule) {
  // Layout and codes typed from tagStandard41h12.json; its outer ring holds data, no quiet ring.
  const std::vector<int> bit_x = {-2, -1, 0,  1,  2,  3,  4,  5,  1,  2,  6, 6, 6, 6,
                                  6,  6,  6,  6,  3,  3,  6,  5,  4,  3,  2, 1, 0, -1,
                                  3,  2,  -2, -2, -2, -2, -2, -2, -2, -2, 1, 1, 2};
  const std::vector<int> bit_y = {-2, -2, -2, -2, -2, -2, -2, -2, 1, 1,  -2, -1, 0, 1,
                                  2,  3,  4,  5,  1,  2,  6,  6,  6, 6,  6,  6,  6, 6,
                                  3,  3,  6,  5,  4,  3,  2,  1,  0, -1, 3,  2,  2};
  const MarkerFamily& family = marker_family("apriltag_41h12");
  expect_same_pixels(print_marker(family, 7, 0.09, 1, 0.0).gray,
                     apriltag_rule(0x1bf244dd573, 9, 5, true, bit_x, bit_y));
  cv::Mat framed;
  cv::copyMakeBorder(apriltag_rule(0x1ee40155a64, 9, 5, true, bit_x, bit_y), framed, 1, 1, 1, 1,
                     cv::BORDER_CONSTANT, cv::Scalar(255));
  expect_same_pixels(print_marker(family, 2114, 0.09, 1, 1.0).gray, framed);
}

// family.h: OpenCV's DICT_APRILTAG_* draw our apriltag_* tags turned by 180 degrees, so what
// OpenCV prints decodes to the same id with rotation 2.
TEST(PrintMarker, OpenCvAprilTagsDecodeHalfTurned) {
  struct OpenCvTag {
    const char* family;
    int id;
    std::uint64_t code;  // row-major, typed from DICT_APRILTAG_36h11.json / _16h5.json
    int n;
  };
  for (const OpenCvTag& tag :
       {OpenCvTag{"apriltag_36h11", 0, 0x21a146bab, 6},
        OpenCvTag{"apriltag_36h11", 300, 0x943ff5124, 6}, OpenCvTag{"apriltag_16h5", 0, 0xd8c4, 4},
        OpenCvTag{"apriltag_16h5", 29, 0x74f5, 4}}) {
    const MarkerFamily& family = marker_family(tag.family);
    const std::optional<CodeMatch> match =
        CodeLookup(family, 0).find(read_print(family, aruco_rule(tag.code, tag.n), 0));
    ASSERT_TRUE(match.has_value()) << tag.family << " " << tag.id;
    EXPECT_EQ(match->id, tag.id);
    EXPECT_EQ(match->rotation, 2);
  }
}

TEST(PrintMarker, PlacesTheSquareAroundTheOrigin) {
  const TargetPrint print = print_marker(marker_family("apriltag_41h12"), 0, 0.09, 10, 1.0);
  EXPECT_EQ(print.gray.cols, 110);
  EXPECT_EQ(print.gray.rows, 110);
  EXPECT_DOUBLE_EQ(print.metres_per_pixel, 0.001);
  EXPECT_NEAR(print.top_left_in_target_m.x(), -0.055, 1e-12);
  EXPECT_NEAR(print.top_left_in_target_m.y(), 0.055, 1e-12);
  ASSERT_EQ(print.keypoints_in_target.size(), 4u);
  const std::array<Eigen::Vector3d, 4> expected = {
      Eigen::Vector3d(-0.045, 0.045, 0), Eigen::Vector3d(0.045, 0.045, 0),
      Eigen::Vector3d(0.045, -0.045, 0), Eigen::Vector3d(-0.045, -0.045, 0)};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR((print.keypoints_in_target[static_cast<std::size_t>(k)] - expected[k]).norm(), 0,
                1e-12);
  }
}

TEST(MarkerGeometry, BorderSquareOfReversedBordersIsInside) {
  // apriltag_41h12: the 5-cell border square centred in the 9-cell marker.
  const auto border = border_corners_in_marker(marker_family("apriltag_41h12"), 0.09);
  EXPECT_NEAR((border[0] - Eigen::Vector3d(-0.025, 0.025, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((border[2] - Eigen::Vector3d(0.025, -0.025, 0)).norm(), 0, 1e-12);
  // Classic: the border is the printed square.
  const auto classic = border_corners_in_marker(marker_family("apriltag_36h11"), 0.08);
  EXPECT_NEAR((classic[1] - Eigen::Vector3d(0.04, 0.04, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((classic[3] - Eigen::Vector3d(-0.04, -0.04, 0)).norm(), 0, 1e-12);
}

TEST(MarkerGeometry, BorderSideAndPrintedSideConvertBothWays) {
  const MarkerFamily& tag41 = marker_family("apriltag_41h12");
  EXPECT_DOUBLE_EQ(border_side_m(tag41, 0.09), 0.05);
  EXPECT_DOUBLE_EQ(printed_side_m(tag41, 0.05), 0.09);
  // The border square's side is what border_corners_in_marker spans.
  const auto border = border_corners_in_marker(tag41, 0.09);
  EXPECT_NEAR((border[1] - border[0]).norm(), border_side_m(tag41, 0.09), 1e-12);
  for (const std::string_view name : marker_family_names()) {
    const MarkerFamily& family = marker_family(name);
    EXPECT_NEAR(printed_side_m(family, border_side_m(family, 0.08)), 0.08, 1e-15) << name;
    if (family.border_polarity() == BorderPolarity::kBlackInside) {
      EXPECT_DOUBLE_EQ(border_side_m(family, 0.08), 0.08) << name;
    } else {
      EXPECT_LT(border_side_m(family, 0.08), 0.08) << name;
    }
  }
  EXPECT_THROW(border_side_m(tag41, 0), InvalidArgument);
  EXPECT_THROW(printed_side_m(tag41, -0.05), InvalidArgument);
}

TEST(PrintMarker, RejectsBadArguments) {
  const MarkerFamily& family = marker_family("apriltag_41h12");
  EXPECT_THROW(print_marker(family, 2115, 0.09, 1), InvalidArgument);
  EXPECT_THROW(print_marker(family, -1, 0.09, 1), InvalidArgument);
  EXPECT_THROW(print_marker(family, 0, 0.09, 0), InvalidArgument);
  EXPECT_THROW(print_marker(family, 0, 0.09, 1, -1.0), InvalidArgument);
  EXPECT_THROW(print_marker(family, 0, 0.0, 1), InvalidArgument);
}

}  // namespace
}  // namespace waymark
