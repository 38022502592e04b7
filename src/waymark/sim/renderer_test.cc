#include <waymark/sim/renderer.h>

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <waymark/core/error.h>
#include <waymark/sim/target_print_from_spec.h>

namespace waymark {
namespace {

constexpr double kHalfSquareM = 0.05;  // the test square's black area is 10 cm across

// A print of one black square (kHalfSquareM * 2 across) in a white border of the same width, so
// the white paper and the white background make one white field around it. Its keypoints are
// the square's corners: top-left, top-right, bottom-right, bottom-left.
TargetPrint black_square_print() {
  TargetPrint print;
  print.gray = cv::Mat(3, 3, CV_8UC1, cv::Scalar(255));
  print.gray.at<std::uint8_t>(1, 1) = 0;
  print.metres_per_pixel = 2 * kHalfSquareM;
  print.top_left_in_target_m = {-3 * kHalfSquareM, 3 * kHalfSquareM};
  const double a = kHalfSquareM;
  print.keypoints_in_target = {{-a, a, 0}, {a, a, 0}, {a, -a, 0}, {-a, -a, 0}};
  return print;
}

Scene square_scene(const Camera& camera, const Rigid3& camera_from_target) {
  Scene scene;
  scene.camera = camera;
  scene.background.grey = 255;
  scene.targets.push_back({"square", black_square_print(), camera_from_target});
  return scene;
}

Camera pinhole_camera() { return Camera(300, 310, 159.3, 121.6, 320, 240); }

Camera distorted_camera() {
  Distortion d;
  d.k1 = -0.28;
  d.k2 = 0.09;
  d.p1 = 0.0012;
  d.p2 = -0.0008;
  d.k3 = -0.01;
  return Camera(300, 310, 159.3, 121.6, 320, 240, d);
}

// Facing the camera (target z toward it), tilted and turned so no edge is near an image axis.
Rigid3 generic_pose() { return Rigid3::from_rpy_deg({158, 17, 14}, {0.012, -0.008, 0.34}); }
// The square's edges almost exactly along the pixel rows and columns: the worst case of grid
// supersampling, where coverage steps in 1/S.
Rigid3 axis_aligned_pose() { return Rigid3::from_rpy_deg({180, 0, 0.3}, {0.0013, 0.0021, 0.3}); }

// Where the image of the square's left (side = -1) or right (side = +1) edge crosses image row
// y: bisection along the edge on Camera::project, the ground truth's own model.
double edge_x_at_row(const Camera& camera, const Rigid3& pose, int side, double y) {
  const auto pixel_at = [&](double s) {
    return *camera.project(pose * Eigen::Vector3d(side * kHalfSquareM, s, 0));
  };
  double lo = -kHalfSquareM;
  double hi = kHalfSquareM;
  const bool rising = pixel_at(hi).y() > pixel_at(lo).y();
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((pixel_at(mid).y() < y) == rising) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return pixel_at(0.5 * (lo + hi)).x();
}

struct EdgeErrors {
  int rows = 0;
  double max_abs_px = 0;
  double mean_px = 0;  // signed: a systematic offset shows here
};

// Per image row through the middle of the square, the left and right edge positions read from
// the coverage (darkness) of the row, against the projected edges averaged over the row's
// height (Simpson). For straight or gently curved edges the row's summed darkness left of a
// fully black pixel is exactly the distance from the edge to that pixel's right side.
EdgeErrors measure_edges(const Scene& scene, const cv::Mat& gray) {
  const Camera& camera = scene.camera;
  const Rigid3& pose = scene.targets.front().camera_from_target;
  const auto project = [&](double x, double y) {
    return *camera.project(pose * Eigen::Vector3d(x, y, 0));
  };
  const double a = kHalfSquareM;
  const int u_mid = static_cast<int>(std::lround(project(0, 0).x()));
  // Rows that cross the left and right edges only, not the top or bottom one.
  const int v_lo = static_cast<int>(std::ceil(std::max(project(-a, a).y(), project(a, a).y()))) + 2;
  const int v_hi =
      static_cast<int>(std::floor(std::min(project(-a, -a).y(), project(a, -a).y()))) - 2;
  EdgeErrors errors;
  double sum = 0;
  for (int v = v_lo; v <= v_hi; ++v) {
    EXPECT_EQ(gray.at<std::uint8_t>(v, u_mid), 0) << "row " << v;
    double left_darkness = 0;
    double right_darkness = 0;
    for (int u = 0; u < gray.cols; ++u) {
      const double darkness = (255.0 - gray.at<std::uint8_t>(v, u)) / 255.0;
      (u <= u_mid ? left_darkness : right_darkness) += darkness;
    }
    const auto strip_mean = [&](int side) {
      return (edge_x_at_row(camera, pose, side, v - 0.5) +
              4 * edge_x_at_row(camera, pose, side, v) +
              edge_x_at_row(camera, pose, side, v + 0.5)) /
             6;
    };
    const double left_error = (u_mid + 0.5 - left_darkness) - strip_mean(-1);
    const double right_error = (u_mid + 0.5 + right_darkness) - strip_mean(+1);
    for (double e : {left_error, right_error}) {
      errors.max_abs_px = std::max(errors.max_abs_px, std::abs(e));
      sum += e;
      ++errors.rows;
    }
  }
  errors.mean_px = sum / errors.rows;
  return errors;
}

TEST(Renderer, SquareEdgesMatchProjectionAtGenericPose) {
  const Scene scene = square_scene(pinhole_camera(), generic_pose());
  const EdgeErrors errors = measure_edges(scene, render(scene, 1).gray);
  ASSERT_GT(errors.rows, 100);  // both edges of > 50 rows
  // Rounding to 8 bits leaves <= 0.5/255 px per edge pixel of a row.
  EXPECT_LT(errors.max_abs_px, 0.01);
  EXPECT_LT(std::abs(errors.mean_px), 0.002);
}

TEST(Renderer, SquareEdgesMatchProjectionWhenAlignedWithPixels) {
  const Scene scene = square_scene(pinhole_camera(), axis_aligned_pose());
  const EdgeErrors errors = measure_edges(scene, render(scene, 1).gray);
  ASSERT_GT(errors.rows, 100);  // both edges of > 50 rows
  EXPECT_LT(errors.max_abs_px, 0.01);
  EXPECT_LT(std::abs(errors.mean_px), 0.002);
}

TEST(Renderer, SquareEdgesMatchProjectionThroughDistortion) {
  for (const Rigid3& pose : {generic_pose(), axis_aligned_pose()}) {
    const Scene scene = square_scene(distorted_camera(), pose);
    const EdgeErrors errors = measure_edges(scene, render(scene, 1).gray);
    ASSERT_GT(errors.rows, 100);  // both edges of > 50 rows
    EXPECT_LT(errors.max_abs_px, 0.01);
    EXPECT_LT(std::abs(errors.mean_px), 0.002);
  }
}

// Targets overlapping on screen take the sampled path (Scene::supersample): its edges stay
// within the edge grid's quantisation, 1 / (2 * edge_supersample) px, and unbiased.
TEST(Renderer, SampledPathEdgesStayWithinTheEdgeGridQuantisation) {
  for (const Rigid3& pose : {generic_pose(), axis_aligned_pose()}) {
    Scene scene = square_scene(pinhole_camera(), pose);
    // A white wall behind the square, filling the view, so every pixel has two candidates.
    TargetPrint wall;
    wall.gray = cv::Mat(1, 1, CV_8UC1, cv::Scalar(255));
    wall.metres_per_pixel = 10;
    wall.top_left_in_target_m = {-5, 5};
    scene.targets.push_back({"wall", wall, Rigid3::from_rpy_deg({180, 0, 0}, {0, 0, 2})});
    const EdgeErrors errors = measure_edges(scene, render(scene, 1).gray);
    ASSERT_GT(errors.rows, 100);
    EXPECT_LT(errors.max_abs_px, 1.0 / (2 * scene.edge_supersample) + 0.005);
    EXPECT_LT(std::abs(errors.mean_px), 0.01);
  }
}

// The intensity-weighted centroid and the area of the dark region against the polygon the
// projected corners span (a pinhole keeps the edges straight).
TEST(Renderer, SquareAreaAndCentroidMatchProjectedPolygon) {
  for (const Rigid3& pose : {generic_pose(), axis_aligned_pose()}) {
    const Scene scene = square_scene(pinhole_camera(), pose);
    const RenderedImage rendered = render(scene, 1);
    double mass = 0;
    Eigen::Vector2d moment = Eigen::Vector2d::Zero();
    for (int v = 0; v < rendered.gray.rows; ++v) {
      for (int u = 0; u < rendered.gray.cols; ++u) {
        const double darkness = (255.0 - rendered.gray.at<std::uint8_t>(v, u)) / 255.0;
        mass += darkness;
        moment += darkness * Eigen::Vector2d(u, v);
      }
    }
    const std::vector<Eigen::Vector2d>& corners = rendered.truth.front().keypoints_px;
    double area = 0;
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector2d& p = corners[i];
      const Eigen::Vector2d& q = corners[(i + 1) % 4];
      const double cross = p.x() * q.y() - q.x() * p.y();
      area += 0.5 * cross;
      centroid += (p + q) * cross / 6;
    }
    centroid /= area;
    area = std::abs(area);
    EXPECT_NEAR(mass, area, 1e-3 * area);
    EXPECT_LT((moment / mass - centroid).norm(), 0.005);
  }
}

TEST(Renderer, KeypointsAreTheCameraProjectionOfTheTargetPoints) {
  Scene scene;
  scene.camera = distorted_camera();
  const Rigid3 pose = Rigid3::from_rpy_deg({165, -12, 8}, {0.02, 0.01, 0.45});
  scene.targets.push_back({"board", target_print_from_spec("checkerboard:7x5:30mm"), pose});
  const RenderedImage rendered = render(scene, 1);
  ASSERT_EQ(rendered.truth.size(), 1u);
  const TargetTruth& truth = rendered.truth.front();
  EXPECT_EQ(truth.name, "board");
  ASSERT_EQ(truth.keypoints_px.size(), 35u);
  ASSERT_EQ(truth.keypoint_visible.size(), 35u);
  // Corner (col, row) of a 7x5 board of 30 mm squares, centred, y up.
  for (int row = 0; row < 5; ++row) {
    for (int col = 0; col < 7; ++col) {
      const Eigen::Vector3d corner((col - 3) * 0.03, (2 - row) * 0.03, 0);
      const Eigen::Vector2d expected = *scene.camera.project(pose * corner);
      EXPECT_LT((truth.keypoints_px[row * 7 + col] - expected).norm(), 1e-12);
      EXPECT_TRUE(truth.keypoint_visible[row * 7 + col]);
    }
  }
}

// A checkerboard inner corner is a saddle: around the true corner the four quadrants are
// black, white, black, white, and the pixels straddling it are grey.
TEST(Renderer, CheckerboardCornersSitAtTheirTruth) {
  Scene scene;
  scene.camera = pinhole_camera();
  scene.targets.push_back({"board", target_print_from_spec("checkerboard:4x3:40mm"),
                           Rigid3::from_rpy_deg({180, 0, 0}, {0, 0, 0.6})});
  const RenderedImage rendered = render(scene, 1);
  const Eigen::Vector2d corner = rendered.truth.front().keypoints_px.front();  // top-left
  const int u = static_cast<int>(std::lround(corner.x()));
  const int v = static_cast<int>(std::lround(corner.y()));
  // The top-left square is black: up-left of the first inner corner is black.
  EXPECT_EQ(rendered.gray.at<std::uint8_t>(v - 3, u - 3), 0);
  EXPECT_EQ(rendered.gray.at<std::uint8_t>(v - 3, u + 3), 255);
  EXPECT_EQ(rendered.gray.at<std::uint8_t>(v + 3, u + 3), 0);
  EXPECT_EQ(rendered.gray.at<std::uint8_t>(v + 3, u - 3), 255);
}

Scene noisy_board_scene() {
  Scene scene;
  scene.camera = pinhole_camera();
  scene.targets.push_back({"board", target_print_from_spec("checkerboard:5x4:30mm"),
                           Rigid3::from_rpy_deg({170, 10, 5}, {0, 0, 0.5})});
  scene.background.kind = Background::Kind::kTexture;
  scene.noise_sigma_grey = 3;
  scene.blur.gaussian_sigma_px = 0.7;
  scene.lighting.gradient = {0.3, -0.2};
  return scene;
}

TEST(Renderer, SameSeedGivesTheSameBytes) {
  const Scene scene = noisy_board_scene();
  const cv::Mat a = render(scene, 42).gray;
  const cv::Mat b = render(scene, 42).gray;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(cv::countNonZero(a != b), 0);
}

TEST(Renderer, DifferentSeedsGiveDifferentNoise) {
  const Scene scene = noisy_board_scene();
  const cv::Mat a = render(scene, 42).gray;
  const cv::Mat b = render(scene, 43).gray;
  EXPECT_GT(cv::countNonZero(a != b), a.total() / 2);
}

TEST(Renderer, NoiseHasTheRequestedSigma) {
  Scene scene;
  scene.camera = Camera(400, 400, 319.5, 239.5, 640, 480);
  scene.background.grey = 128;
  scene.noise_sigma_grey = 6;
  const cv::Mat gray = render(scene, 7).gray;
  cv::Scalar mean, stddev;
  cv::meanStdDev(gray, mean, stddev);
  // Rounding adds 1/12 grey^2 of variance; 307200 samples pin the sigma to ~0.2%.
  EXPECT_NEAR(mean[0], 128.0, 0.05);
  EXPECT_NEAR(stddev[0], std::sqrt(36.0 + 1.0 / 12), 0.05);
}

TEST(Renderer, OccludedKeypointsAreFlaggedAndPainted) {
  Scene scene;
  scene.camera = pinhole_camera();
  scene.targets.push_back({"board", target_print_from_spec("checkerboard:4x3:40mm"),
                           Rigid3::from_rpy_deg({180, 0, 0}, {0, 0, 0.6})});
  // Corners of this board lie 20 px apart around the centre: x 129.3..189.3, y 101.6..141.6.
  // The rectangle covers the left column of corners only.
  scene.occluders.push_back(Occluder::rectangle({100, 80}, {140, 170}, 90));
  const RenderedImage rendered = render(scene, 1);
  const TargetTruth& truth = rendered.truth.front();
  for (std::size_t i = 0; i < truth.keypoints_px.size(); ++i) {
    const bool inside = truth.keypoints_px[i].x() < 140;
    EXPECT_EQ(truth.keypoint_visible[i], !inside) << "keypoint " << i;
  }
  EXPECT_EQ(rendered.gray.at<std::uint8_t>(120, 120), 90);
  EXPECT_EQ(rendered.gray.at<std::uint8_t>(100, 110), 90);
}

TEST(Renderer, CircleOccluderHidesTheKeypointsInsideIt) {
  Scene scene;
  scene.camera = pinhole_camera();
  scene.targets.push_back({"board", target_print_from_spec("checkerboard:4x3:40mm"),
                           Rigid3::from_rpy_deg({180, 0, 0}, {0, 0, 0.6})});
  const Eigen::Vector2d centre(159.3, 121.6);
  scene.occluders.push_back(Occluder::circle(centre, 15, 200));
  const RenderedImage rendered = render(scene, 1);
  const TargetTruth& truth = rendered.truth.front();
  int hidden = 0;
  for (std::size_t i = 0; i < truth.keypoints_px.size(); ++i) {
    const bool inside = (truth.keypoints_px[i] - centre).norm() < 15;
    EXPECT_EQ(truth.keypoint_visible[i], !inside) << "keypoint " << i;
    hidden += inside ? 1 : 0;
  }
  EXPECT_EQ(hidden, 2);  // the two centre corners, 20 px from the centre
  EXPECT_EQ(rendered.gray.at<std::uint8_t>(121, 159), 200);
}

TEST(Renderer, KeypointsOutsideTheImageAreNotVisible) {
  Scene scene;
  scene.camera = pinhole_camera();
  // Shifted right so the right columns of corners fall beyond x = 319.5.
  scene.targets.push_back({"board", target_print_from_spec("checkerboard:6x3:40mm"),
                           Rigid3::from_rpy_deg({180, 0, 0}, {0.3, 0, 0.6})});
  const TargetTruth truth = render(scene, 1).truth.front();
  int outside = 0;
  for (std::size_t i = 0; i < truth.keypoints_px.size(); ++i) {
    const bool in_image = truth.keypoints_px[i].x() < 319.5;
    EXPECT_EQ(truth.keypoint_visible[i], in_image);
    outside += in_image ? 0 : 1;
  }
  EXPECT_GT(outside, 0);
}

TEST(Renderer, BackFacesAreNotDrawn) {
  Scene scene;
  scene.camera = pinhole_camera();
  scene.background.grey = 77;
  // Identity rotation: the target's z points away from the camera, its face away too.
  scene.targets.push_back({"board", target_print_from_spec("checkerboard:4x3:40mm"),
                           Rigid3::from_rpy_deg({0, 0, 0}, {0, 0, 0.6})});
  const RenderedImage rendered = render(scene, 1);
  EXPECT_EQ(cv::countNonZero(rendered.gray != 77), 0);
  for (bool visible : rendered.truth.front().keypoint_visible) EXPECT_FALSE(visible);
}

TEST(Renderer, NearerTargetHidesTheFartherOnesKeypoints) {
  Scene scene;
  scene.camera = pinhole_camera();
  scene.targets.push_back({"far", target_print_from_spec("checkerboard:4x3:40mm"),
                           Rigid3::from_rpy_deg({180, 0, 0}, {0, 0, 0.8})});
  // A plain white card nearer the camera, covering the left half of the far board's view.
  TargetPrint card;
  card.gray = cv::Mat(1, 1, CV_8UC1, cv::Scalar(255));
  card.metres_per_pixel = 0.1;
  card.top_left_in_target_m = {-0.05, 0.05};
  scene.targets.push_back({"card", card, Rigid3::from_rpy_deg({180, 0, 0}, {-0.05, 0, 0.4})});
  const RenderedImage rendered = render(scene, 1);
  const TargetTruth& far = rendered.truth.front();
  // The card spans x in [-0.1, 0] m at 0.4 m: pixels up to cx, over the middle rows.
  int hidden = 0;
  for (std::size_t i = 0; i < far.keypoints_px.size(); ++i) {
    const bool behind_card = far.keypoints_px[i].x() < 159.3;
    EXPECT_EQ(far.keypoint_visible[i], !behind_card) << "keypoint " << i;
    hidden += behind_card ? 1 : 0;
  }
  EXPECT_EQ(hidden, 6);
  // And the card is drawn in front: white where the far board has its black top-left square.
  const Eigen::Vector2d top_left = far.keypoints_px.front();
  EXPECT_EQ(rendered.gray.at<std::uint8_t>(static_cast<int>(top_left.y()) - 5,
                                           static_cast<int>(top_left.x()) - 5),
            255);
}

// Nine cards stacked along the optical axis, the nearest listed first: the nearest one wins
// wherever it covers, also for the ninth, which a block holds beyond the fast path's eight.
TEST(Renderer, NearestOfManyStackedTargetsWins) {
  Scene scene;
  scene.camera = pinhole_camera();
  for (int i = 0; i < 9; ++i) {
    TargetPrint card;
    card.gray = cv::Mat(1, 1, CV_8UC1, cv::Scalar(20 + 25 * i));
    // Farther cards are larger so each one's rim shows around the nearer ones: card i spans
    // 30 * (1 + 0.3 * i) px either side of the principal point.
    const double depth_m = 0.5 + 0.05 * i;
    card.metres_per_pixel = 0.1 * depth_m * (1 + 0.3 * i) / 0.5;
    card.top_left_in_target_m = {-0.5 * card.metres_per_pixel, 0.5 * card.metres_per_pixel};
    scene.targets.push_back(
        {"card" + std::to_string(i), card, Rigid3::from_rpy_deg({180, 0, 0}, {0, 0, depth_m})});
  }
  // Overlapping targets take the sampled path; one sample per pixel is enough to see who wins
  // inside the cards and keeps the test fast.
  scene.supersample = 1;
  scene.edge_supersample = 1;
  const cv::Mat gray = render(scene, 1).gray;
  EXPECT_EQ(gray.at<std::uint8_t>(122, 159), 20);         // card 0, +-30 px
  EXPECT_EQ(gray.at<std::uint8_t>(122, 159 + 35), 45);    // card 1, +-39 px
  EXPECT_EQ(gray.at<std::uint8_t>(122, 159 - 44), 70);    // card 2, +-48 px
  EXPECT_EQ(gray.at<std::uint8_t>(122, 159 + 97), 220);   // card 8, +-102 px
  EXPECT_EQ(gray.at<std::uint8_t>(122, 159 + 110), 128);  // the background
}

TEST(Renderer, BlurKeepsTheSquareCentred) {
  Scene scene = square_scene(pinhole_camera(), generic_pose());
  const RenderedImage sharp = render(scene, 1);
  scene.blur.gaussian_sigma_px = 1.5;
  scene.blur.motion_length_px = 7;
  scene.blur.motion_angle_deg = 33;
  const RenderedImage blurred = render(scene, 1);
  const auto centroid = [](const cv::Mat& gray) {
    double mass = 0;
    Eigen::Vector2d moment = Eigen::Vector2d::Zero();
    for (int v = 0; v < gray.rows; ++v) {
      for (int u = 0; u < gray.cols; ++u) {
        const double darkness = 255.0 - gray.at<std::uint8_t>(v, u);
        mass += darkness;
        moment += darkness * Eigen::Vector2d(u, v);
      }
    }
    return Eigen::Vector2d(moment / mass);
  };
  EXPECT_GT(cv::norm(sharp.gray, blurred.gray, cv::NORM_INF), 50);
  EXPECT_LT((centroid(sharp.gray) - centroid(blurred.gray)).norm(), 0.01);
}

// A grey card (192) over a darker background (64) whose left edge projects onto the image
// column `edge_u` (a vertical edge; the card covers every pixel right of it).
Scene step_edge_scene(double edge_u) {
  Scene scene;
  scene.camera = Camera(300, 300, edge_u, 119.5, 320, 240);
  scene.background.grey = 64;
  TargetPrint card;
  card.gray = cv::Mat(1, 1, CV_8UC1, cv::Scalar(192));
  card.metres_per_pixel = 1;
  card.top_left_in_target_m = {0, 0.5};  // x from 0 (the optical axis) to 1 m at 0.5 m
  scene.targets.push_back({"card", card, Rigid3::from_rpy_deg({180, 0, 0}, {0, 0, 0.5})});
  return scene;
}

// The edge's position along row `v`, from the row's coverage: the summed brightness above the
// dark side, in units of the step, counted back from the row's end. Exact for a box-filtered
// step, and unchanged by any symmetric filter that keeps the mean.
double edge_position(const cv::Mat& gray, int v) {
  double covered = 0;
  for (int u = 0; u < gray.cols; ++u) covered += (gray.at<std::uint8_t>(v, u) - 64.0) / 128.0;
  return gray.cols - 0.5 - covered;
}

TEST(Renderer, SharpeningOvershootsBothSidesOfAnEdgeAndKeepsItInPlace) {
  // On a pixel boundary (between columns 159 and 160): the pixels beside the edge overshoot by
  // amount * step * (1 - w0) / 2, w0 the centre weight of the sampled Gaussian.
  Scene scene = step_edge_scene(159.5);
  scene.sharpening = {0.8, 1.0};
  double weight_sum = 0;
  for (int k = -4; k <= 4; ++k) weight_sum += std::exp(-0.5 * k * k);
  const double overshoot = 0.8 * 128 * (1 - 1 / weight_sum) / 2;  // 30.8
  const cv::Mat gray = render(scene, 1).gray;
  for (int v = 100; v < 140; v += 13) {
    EXPECT_NEAR(gray.at<std::uint8_t>(v, 159), 64 - overshoot, 1.0);
    EXPECT_NEAR(gray.at<std::uint8_t>(v, 160), 192 + overshoot, 1.0);
    // Far from the edge the mask does nothing.
    EXPECT_EQ(gray.at<std::uint8_t>(v, 150), 64);
    EXPECT_EQ(gray.at<std::uint8_t>(v, 170), 192);
  }
  // Anywhere between pixel centres the edge stays where the unsharpened render has it, on both
  // sides darker and lighter than the flat greys, and the same scene gives the same bytes.
  for (const double edge_u : {159.5, 159.2, 160.85}) {
    Scene sharp = step_edge_scene(edge_u);
    sharp.sharpening = {1.2, 1.5};
    const cv::Mat plain = render(step_edge_scene(edge_u), 1).gray;
    const cv::Mat sharpened = render(sharp, 1).gray;
    EXPECT_EQ(cv::countNonZero(sharpened != render(sharp, 1).gray), 0);
    for (int v = 100; v < 140; v += 13) {
      EXPECT_NEAR(edge_position(plain, v), edge_u, 0.01);
      EXPECT_NEAR(edge_position(sharpened, v), edge_u, 0.03) << edge_u;
      double lo = 255, hi = 0;
      for (int u = 150; u < 170; ++u) {
        lo = std::min<double>(lo, sharpened.at<std::uint8_t>(v, u));
        hi = std::max<double>(hi, sharpened.at<std::uint8_t>(v, u));
      }
      EXPECT_LT(lo, 64 - 20);
      EXPECT_GT(hi, 192 + 20);
    }
  }
  scene.sharpening.radius_px = 0;
  EXPECT_THROW(render(scene, 1), InvalidArgument);
}

// Rendered finer and shrunk by nearest neighbour, each pixel sees a fifth of itself: the
// square's edges step from ink to paper within one pixel, so each row's edge lands up to half
// a pixel off, but they stay where the truth says on average over an edge that crosses the
// pixel grid, and the truth is the camera's as given. An edge along the pixel grid keeps one
// phase, so it is off by the same amount all along.
TEST(Renderer, DownscaledRenderStairStepsEdgesAboutTheirTruth) {
  for (const auto& [pose, crosses_grid] :
       {std::pair{generic_pose(), true}, std::pair{axis_aligned_pose(), false}}) {
    const Scene exact = square_scene(pinhole_camera(), pose);
    Scene downscaled = exact;
    downscaled.downscale_factor = 5;
    const RenderedImage rendered = render(downscaled, 1);
    EXPECT_EQ(rendered.truth.front().keypoints_px, render(exact, 1).truth.front().keypoints_px);
    const EdgeErrors errors = measure_edges(downscaled, rendered.gray);
    ASSERT_GT(errors.rows, 100);
    EXPECT_LT(errors.max_abs_px, 0.5 + 0.1);
    if (crosses_grid) {
      EXPECT_GT(errors.max_abs_px, 0.3);
      EXPECT_LT(std::abs(errors.mean_px), 0.03);
    }
  }
  // The image-space fields follow: a shadow over the left half dims the same pixels.
  Scene shaded;
  shaded.camera = pinhole_camera();
  shaded.background.grey = 200;
  Shadow shadow;
  shadow.polygon_px = {{-10, -10}, {100.25, -10}, {100.25, 250}, {-10, 250}};
  shadow.factor = 0.5;
  shaded.shadows.push_back(shadow);
  shaded.downscale_factor = 3;
  const cv::Mat gray = render(shaded, 1).gray;
  EXPECT_EQ(gray.at<std::uint8_t>(120, 98), 100);
  EXPECT_EQ(gray.at<std::uint8_t>(120, 102), 200);
}

TEST(Renderer, LightingScalesInkAndPaper) {
  Scene scene;
  scene.camera = pinhole_camera();
  scene.targets.push_back({"board", target_print_from_spec("checkerboard:4x3:40mm"),
                           Rigid3::from_rpy_deg({180, 0, 0}, {0, 0, 0.6})});
  scene.lighting.contrast = 0.4;
  scene.lighting.gain = 0.8;
  scene.lighting.offset_grey = 10;
  const RenderedImage rendered = render(scene, 1);
  const Eigen::Vector2d corner = rendered.truth.front().keypoints_px.front();
  const int u = static_cast<int>(std::lround(corner.x()));
  const int v = static_cast<int>(std::lround(corner.y()));
  // ink: 0.8 * (127.5 - 0.4 * 127.5) + 10 = 71.2; paper: 0.8 * (127.5 + 0.4 * 127.5) + 10 = 152.8
  EXPECT_EQ(rendered.gray.at<std::uint8_t>(v - 3, u - 3), 71);
  EXPECT_EQ(rendered.gray.at<std::uint8_t>(v - 3, u + 3), 153);
}

TEST(Renderer, GradientRaisesTheLightAcrossTheImage) {
  Scene scene;
  scene.camera = pinhole_camera();
  scene.background.grey = 100;
  scene.lighting.gradient = {0.4, -0.2};
  const cv::Mat gray = render(scene, 1).gray;
  // Light factor 1 + 0.4 * (u / 319 - 0.5) - 0.2 * (v / 239 - 0.5).
  EXPECT_EQ(gray.at<std::uint8_t>(0, 0), 90);       // 100 * (1 - 0.2 + 0.1)
  EXPECT_EQ(gray.at<std::uint8_t>(0, 319), 130);    // 100 * (1 + 0.2 + 0.1)
  EXPECT_EQ(gray.at<std::uint8_t>(239, 319), 110);  // 100 * (1 + 0.2 - 0.1)
}

TEST(Renderer, ShadowDimsTheLightInsideItsPolygonOnly) {
  Scene scene;
  scene.camera = pinhole_camera();
  scene.background.grey = 200;
  scene.lighting.gain = 0.9;
  // A half-plane x < 100.25 (reaching past the image), keeping 40 % of the light.
  Shadow shadow;
  shadow.polygon_px = {{-10, -10}, {100.25, -10}, {100.25, 250}, {-10, 250}};
  shadow.factor = 0.4;
  scene.shadows.push_back(shadow);
  const cv::Mat gray = render(scene, 1).gray;
  EXPECT_EQ(gray.at<std::uint8_t>(120, 50), 72);    // 200 * 0.9 * 0.4
  EXPECT_EQ(gray.at<std::uint8_t>(120, 98), 72);    // just inside
  EXPECT_EQ(gray.at<std::uint8_t>(120, 102), 180);  // just outside: 200 * 0.9
  EXPECT_EQ(gray.at<std::uint8_t>(5, 150), 180);
  // The edge pixels are between the two (anti-aliased as the occluders are).
  EXPECT_GE(gray.at<std::uint8_t>(120, 100), 72);
  EXPECT_LE(gray.at<std::uint8_t>(120, 101), 180);
  scene.shadows.front().factor = 1.0;  // would not be a shadow
  EXPECT_THROW(render(scene, 1), InvalidArgument);
}

TEST(Renderer, TextureBackgroundDependsOnItsOwnSeedOnly) {
  Scene scene;
  scene.camera = pinhole_camera();
  scene.background.kind = Background::Kind::kTexture;
  scene.background.texture_seed = 3;
  const cv::Mat a = render(scene, 1).gray;
  const cv::Mat b = render(scene, 2).gray;  // another render seed: no noise, same clutter
  EXPECT_EQ(cv::countNonZero(a != b), 0);
  scene.background.texture_seed = 4;
  const cv::Mat c = render(scene, 1).gray;
  EXPECT_GT(cv::countNonZero(a != c), a.total() / 4);
  // Clutter, not a flat field: a wide spread of greys and many edges.
  cv::Scalar mean, stddev;
  cv::meanStdDev(a, mean, stddev);
  EXPECT_GT(stddev[0], 25);
}

TEST(Renderer, SpecularHotSpotSaturatesAtItsCentre) {
  Scene scene;
  scene.camera = pinhole_camera();
  scene.background.grey = 100;
  scene.lighting.specular_centre_px = {60, 50};
  scene.lighting.specular_radius_px = 10;
  scene.lighting.specular_peak_grey = 300;
  const cv::Mat gray = render(scene, 1).gray;
  EXPECT_EQ(gray.at<std::uint8_t>(50, 60), 255);
  // Three sigma out: 100 + 300 * exp(-4.5) = 103.3.
  EXPECT_EQ(gray.at<std::uint8_t>(50, 90), 103);
  EXPECT_EQ(gray.at<std::uint8_t>(200, 300), 100);
}

TEST(Renderer, JpegCompressionKeepsSizeAndChangesPixels) {
  Scene scene = noisy_board_scene();
  const cv::Mat raw = render(scene, 5).gray;
  scene.jpeg_quality = 30;
  const cv::Mat compressed = render(scene, 5).gray;
  ASSERT_EQ(compressed.size(), raw.size());
  ASSERT_EQ(compressed.type(), CV_8UC1);
  EXPECT_GT(cv::countNonZero(compressed != raw), 0);
  EXPECT_LT(cv::norm(compressed, raw, cv::NORM_L1) / raw.total(), 10.0);
}

TEST(Renderer, InvalidSceneIsRejected) {
  Scene scene = square_scene(pinhole_camera(), generic_pose());
  scene.supersample = 0;
  EXPECT_THROW(render(scene, 1), InvalidArgument);
  scene = square_scene(pinhole_camera(), generic_pose());
  scene.targets.push_back(scene.targets.front());  // same name twice
  EXPECT_THROW(render(scene, 1), InvalidArgument);
}

}  // namespace
}  // namespace waymark
