#include <waymark/print/grid_sheet.h>

#include <cstdint>
#include <numbers>
#include <optional>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <opencv2/imgcodecs.hpp>

#include <waymark/boards/board_detector.h>
#include <waymark/boards/grid_print.h>
#include <waymark/core/error.h>
#include <waymark/core/image_view.h>
#include <waymark/markers/family.h>
#include <waymark/pose/board_pose.h>
#include <waymark/sim/renderer.h>

namespace waymark {
namespace {

constexpr int kDpi = 200;

// The page as printed at kDpi, as a target whose frame is the board's: origin at the centre of
// the markers' extent, x right, y up (docs/ARCHITECTURE.md).
TargetPrint printed_page(const GridBoardSpec& board, const GridSheet& sheet) {
  const std::vector<std::uint8_t> png = page_png(sheet.page, kDpi);
  TargetPrint print;
  print.gray = cv::imdecode(png, cv::IMREAD_GRAYSCALE);
  print.metres_per_pixel = 0.0254 / kDpi;
  const double pitch_m = board.marker_m + board.gap_m;
  const double centre_x_m = sheet.board_left_m + 0.5 * (board.markers_x * pitch_m - board.gap_m);
  const double centre_y_m = sheet.board_top_m + 0.5 * (board.markers_y * pitch_m - board.gap_m);
  print.top_left_in_target_m = Eigen::Vector2d(-centre_x_m, centre_y_m);
  return print;
}

// Seen from 0.45 m, tilted 25 degrees about the board's vertical axis.
RenderedImage rendered_view(TargetPrint print, Rigid3 camera_from_board) {
  Scene scene;
  scene.camera = Camera::from_horizontal_fov_deg(60, 1280, 720);
  scene.targets.push_back(SceneTarget{"grid", std::move(print), camera_from_board});
  return render(scene, 7);
}

Rigid3 tilted_view() {
  const Eigen::Quaterniond facing(
      Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()) *
      Eigen::AngleAxisd(25 * std::numbers::pi / 180, Eigen::Vector3d::UnitY()));
  return Rigid3(facing, Eigen::Vector3d(0.01, -0.005, 0.45));
}

void expect_board_pose(const GridBoardSpec& board, const RenderedImage& image,
                       const Rigid3& truth) {
  const BoardDetection detection = BoardDetector(board).detect(view_of(image.gray));
  ASSERT_EQ(detection.markers.size(), static_cast<std::size_t>(board.marker_count()));
  for (int id = 0; id < board.marker_count(); ++id) {
    EXPECT_EQ(detection.markers[static_cast<std::size_t>(id)].detection.id, id);
  }
  const std::optional<BoardPose> pose =
      solve_board_pose(Camera::from_horizontal_fov_deg(60, 1280, 720), detection);
  ASSERT_TRUE(pose.has_value());
  EXPECT_TRUE(pose->rejected_marker_ids.empty());
  const Rigid3& solved = pose->pose.camera_from_target;
  EXPECT_LT((solved.translation_m() - truth.translation_m()).norm(), 1e-3);
  EXPECT_LT(solved.rotation().angularDistance(truth.rotation()) * 180 / std::numbers::pi, 0.3);
}

// Printed on A4 (in landscape: 200 mm wide with its margins), the page rendered as a target is the
// board of its spec: every marker found with its id, and the board's pose that of the page's board.
TEST(GridSheet, PrintedPageRenderedIsTheBoardOfTheSpec) {
  const GridBoardSpec board{4, 3, 0.035, 0.012, "aruco_6x6_250"};
  const GridSheet sheet = grid_sheet(board, parse_paper("a4"));
  EXPECT_NEAR(sheet.page.width_m, 0.297, 1e-9);
  EXPECT_NEAR(sheet.page.height_m, 0.210, 1e-9);
  const Rigid3 truth = tilted_view();
  expect_board_pose(board, rendered_view(printed_page(board, sheet), truth), truth);
}

// The renderer's print of the spec (sim/target_print_from_spec.h) gives the same board.
TEST(GridSheet, RendererPrintIsTheBoardOfTheSpec) {
  const GridBoardSpec board{3, 2, 0.05, 0.0675, "apriltag_36h11"};
  const Rigid3 truth = tilted_view();
  expect_board_pose(board, rendered_view(print_grid_board(board), truth), truth);
}

// The AGV study's sheet (issue 14): 3 markers of 50 mm at 117.5 mm centres, 285 mm with their
// gaps, fits A4 in landscape only without the 10 mm paper margins.
TEST(GridSheet, MarginIsTwoCells) {
  const GridBoardSpec board{3, 1, 0.05, 0.0675, "apriltag_36h11"};
  const GridSheet sheet = grid_sheet(board, parse_paper("fit"));
  // apriltag_36h11's printed square is 8 cells: 2 cells are 12.5 mm.
  ASSERT_EQ(marker_family("apriltag_36h11").grid_cells(), 8);
  EXPECT_NEAR(sheet.board_left_m, 0.0125, 1e-12);
  EXPECT_NEAR(sheet.board_top_m, 0.0125, 1e-12);
  EXPECT_NEAR(sheet.page.width_m, 0.285 + 0.025, 1e-12);
  EXPECT_NEAR(sheet.page.height_m, 0.050 + 0.025 + kLabelBandM, 1e-12);
  EXPECT_THROW(grid_sheet(board, parse_paper("a4")), InvalidArgument);
}

TEST(GridSheet, TooBigForThePaperSaysSo) {
  const GridBoardSpec board{6, 8, 0.04, 0.01, "aruco_6x6_250"};
  EXPECT_THROW(grid_sheet(board, parse_paper("a4")), InvalidArgument);
  EXPECT_NO_THROW(grid_sheet(board, parse_paper("fit")));
}

}  // namespace
}  // namespace waymark
