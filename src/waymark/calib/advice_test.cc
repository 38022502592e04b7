#include <waymark/calib/advice.h>

#include <numbers>

#include <gtest/gtest.h>

namespace waymark {
namespace {

constexpr int kViews = 16;

// Facing the camera, then turned by `deg` about the board's x (up/down) or y (left/right) axis.
Rigid3 tilted_pose(double deg, bool about_x) {
  const Eigen::Matrix3d facing = Eigen::Vector3d(1, -1, -1).asDiagonal();
  const Eigen::Vector3d axis = about_x ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Matrix3d rotation =
      facing * Eigen::AngleAxisd(deg * std::numbers::pi / 180, axis).toRotationMatrix();
  return Rigid3(Eigen::Quaterniond(rotation), Eigen::Vector3d(0, 0, 0.6));
}

// A calibration that every rule is happy with: 16 views tilted 35 degrees alternately up/down
// and left/right, sharp, low error, tight deviations, corners in every cell of the image.
struct Fixture {
  CalibrationResult result;
  std::vector<CalibrationView> views;

  Fixture() {
    result.fit.camera = Camera(1000, 1000, 639.5, 359.5, 1280, 720);
    result.fit.rms_px = 0.2;
    result.fit.std_dev.fx_px = 0.5;
    result.fit.std_dev.fy_px = 0.5;
    result.fit.std_dev.cx_px = 0.6;
    result.fit.std_dev.cy_px = 0.6;
    for (int i = 0; i < kViews; ++i) {
      CalibrationView view;
      // Appended rather than "v" + to_string: g++ 12 warns falsely (-Wrestrict) on the latter.
      view.source = "v";
      view.source += std::to_string(i);
      view.blur_px = 0.7;
      views.push_back(view);
      result.fit.views.push_back({i, view.source, 0.2, tilted_pose(i % 2 ? 35 : -35, i % 4 < 2)});
    }
    // Corners over the whole image, spread across the views.
    for (int y = 10; y < 720; y += 40) {
      for (int x = 10; x < 1280; x += 40) views[(x + y) % kViews].corners_px.emplace_back(x, y);
    }
    result.views_given = kViews;
  }
  CoverageMap coverage() const { return CoverageMap(views, 1280, 720); }
  std::vector<std::string> advice() const { return calibration_advice(result, views, coverage()); }
};

bool mentions(const std::vector<std::string>& advice, const std::string& words) {
  for (const std::string& line : advice) {
    if (line.find(words) != std::string::npos) return true;
  }
  return false;
}

TEST(Advice, GoodViewsGetOneReassuringLine) {
  const std::vector<std::string> advice = Fixture().advice();
  ASSERT_EQ(advice.size(), 1u) << ::testing::PrintToString(advice);
  EXPECT_TRUE(mentions(advice, "look good"));
}

TEST(Advice, FrontoParallelViewsAskForMoreTilt) {
  Fixture f;
  for (ViewFit& view : f.result.fit.views) view.camera_from_board = tilted_pose(8, true);
  EXPECT_TRUE(mentions(f.advice(), "tilt the board more"));
  EXPECT_TRUE(mentions(f.advice(), "only 8 degrees"));
}

TEST(Advice, TiltsAboutOneAxisAskForTheOther) {
  Fixture f;
  for (ViewFit& view : f.result.fit.views) view.camera_from_board = tilted_pose(35, true);
  EXPECT_TRUE(mentions(f.advice(), "tilt the board in both directions"));
  EXPECT_TRUE(mentions(f.advice(), "left or right"));
}

TEST(Advice, CentreOnlyViewsAskToCoverTheCorners) {
  Fixture f;
  for (CalibrationView& view : f.views) view.corners_px = {{640, 360}, {700, 400}};
  const std::vector<std::string> advice = f.advice();
  EXPECT_TRUE(mentions(advice, "cover the image corners"));
  EXPECT_TRUE(mentions(advice, "top-left, top-right, bottom-right, bottom-left"));
  EXPECT_TRUE(mentions(advice, "spread the views"));
}

TEST(Advice, NamesTheBlurredViews) {
  Fixture f;
  for (const int i : {2, 5, 7}) f.views[i].blur_px = 3.0;
  EXPECT_TRUE(mentions(f.advice(), "these 3 views are blurred: v2, v5, v7"));
}

TEST(Advice, NamesRejectedViewsAndHighError) {
  Fixture f;
  f.result.rejected.push_back({3, "v3", 4.0, "too far off"});
  f.result.fit.rms_px = 1.6;
  const std::vector<std::string> advice = f.advice();
  EXPECT_TRUE(mentions(advice, "1 view was dropped as outliers (v3)"));
  EXPECT_TRUE(mentions(advice, "reprojection error is high (1.6 px RMS)"));
}

TEST(Advice, FewViewsAndUncertainIntrinsicsAskForMoreViews) {
  Fixture f;
  f.result.fit.views.resize(6);
  f.result.fit.std_dev.fx_px = 12;  // 1.2 %
  f.result.fit.std_dev.cx_px = 20;  // 1.6 % of the width
  const std::vector<std::string> advice = f.advice();
  EXPECT_TRUE(mentions(advice, "take more views: only 6"));
  EXPECT_TRUE(mentions(advice, "focal length is uncertain (1 sigma 1.2 %)"));
  EXPECT_TRUE(mentions(advice, "principal point is uncertain"));
}

TEST(Advice, TiltOfAFacingBoardIsZero) {
  EXPECT_NEAR(board_tilt_deg(tilted_pose(0, true)), 0, 1e-9);
  EXPECT_NEAR(board_tilt_deg(tilted_pose(30, false)), 30, 1e-9);
}

}  // namespace
}  // namespace waymark
