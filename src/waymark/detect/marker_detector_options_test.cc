// Options are checked at construction with messages that name the field and the fix.
#include <waymark/detect/marker_detector.h>

#include <string>
#include <string_view>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <waymark/core/error.h>

namespace waymark {
namespace {

// The message of the InvalidArgument that `options` raise, or "" when they are valid.
std::string complaint(const MarkerDetectorOptions& options) {
  try {
    options.validate();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "";
}

TEST(MarkerDetectorOptions, DefaultsAreValid) { EXPECT_EQ(complaint({}), ""); }

// By default a family is corrected up to its bound unless that lets over 2 % of random codes
// decode; a max_bit_errors that is set is taken as given, within the bound.
TEST(MarkerDetectorOptions, DefaultBitErrorsStopWhereClutterWouldDecode) {
  const MarkerDetectorOptions defaults;
  EXPECT_EQ(defaults.bit_errors_for(marker_family("apriltag_36h11")), 5);
  EXPECT_EQ(defaults.bit_errors_for(marker_family("aruco_6x6_250")), 5);
  EXPECT_EQ(defaults.bit_errors_for(marker_family("apriltag_25h9")), 3);  // 4 bits: 6.4 %
  EXPECT_EQ(defaults.bit_errors_for(marker_family("aruco_4x4_250")), 0);  // 1 bit: 26 %
  EXPECT_EQ(defaults.bit_errors_for(marker_family("apriltag_16h5")), 0);  // 1 bit: 3.1 %
  for (const std::string_view name : marker_family_names()) {
    const MarkerFamily& family = marker_family(name);
    const int bits = defaults.bit_errors_for(family);
    EXPECT_LE(bits, family.max_correctable_bits()) << name;
    if (bits > 0) {
      EXPECT_LE(family.random_match_fraction(bits), 0.02) << name;
    }
    if (bits < family.max_correctable_bits()) {
      EXPECT_GT(family.random_match_fraction(bits + 1), 0.02) << name;
    }
  }
  MarkerDetectorOptions set;
  set.max_bit_errors = 1;
  EXPECT_EQ(set.bit_errors_for(marker_family("aruco_4x4_250")), 1);
  EXPECT_EQ(set.bit_errors_for(marker_family("apriltag_36h11")), 1);
  EXPECT_EQ(set.bit_errors_for(marker_family("aruco_4x4_1000")), 0);
}

TEST(MarkerDetectorOptions, BadFieldsAreNamed) {
  MarkerDetectorOptions o;
  o.families.clear();
  EXPECT_NE(complaint(o).find("families"), std::string::npos);
  o = {};
  o.families = {"apriltag_36h11", "apriltag_36h11"};
  EXPECT_NE(complaint(o).find("twice"), std::string::npos);
  o = {};
  o.max_bit_errors = -2;
  EXPECT_NE(complaint(o).find("max_bit_errors"), std::string::npos);
  o = {};
  o.decimation = 0;
  EXPECT_NE(complaint(o).find("decimation"), std::string::npos);
  o = {};
  o.threads = 0;
  EXPECT_NE(complaint(o).find("threads"), std::string::npos);
  o = {};
  o.min_contrast_grey = 0;
  EXPECT_NE(complaint(o).find("min_contrast_grey"), std::string::npos);
  o = {};
  o.min_side_px = 2;
  EXPECT_NE(complaint(o).find("min_side_px"), std::string::npos);
  o = {};
  o.max_border_error_fraction = 0.7;
  EXPECT_NE(complaint(o).find("max_border_error_fraction"), std::string::npos);
}

TEST(MarkerDetectorOptions, UnknownFamilyRaisesInvalidArgument) {
  MarkerDetectorOptions o;
  o.families = {"apriltag_36h12"};
  EXPECT_THROW(MarkerDetector{o}, InvalidArgument);
}

TEST(MarkerDetector, EmptyAndFlatImagesGiveNothing) {
  const MarkerDetector detector;
  EXPECT_TRUE(detector.detect(GrayImageView{}).empty());
  const cv::Mat flat(240, 320, CV_8UC1, cv::Scalar(200));
  EXPECT_TRUE(detector.detect(view_of(flat)).empty());
  const cv::Mat tiny(3, 2, CV_8UC1, cv::Scalar(0));
  EXPECT_TRUE(detector.detect(view_of(tiny)).empty());
}

// Found by fuzz/marker_detector_fuzz (its corpus keeps the input): shrinking a 210x1 image by 2
// made OpenCV's resize throw on the empty size.
TEST(MarkerDetector, ImageThinnerThanTheDecimationGivesNothing) {
  MarkerDetectorOptions options;
  options.decimation = 2;
  const MarkerDetector detector(options);
  const cv::Mat row(1, 210, CV_8UC1, cv::Scalar(0));
  EXPECT_TRUE(detector.detect(view_of(row)).empty());
  const cv::Mat column(210, 1, CV_8UC1, cv::Scalar(0));
  EXPECT_TRUE(detector.detect(view_of(column)).empty());
}

}  // namespace
}  // namespace waymark
