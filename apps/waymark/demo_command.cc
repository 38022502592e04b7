// waymark demo: the built-in example that needs no camera. A go-kart closes in on the
// checkerboard on the kart ahead (3 m to 0.5 m, turning and tilting); waymark renders the
// sequence, tracks the board with the smoothed pose, prints the pose stream (JSON lines on
// stdout), writes annotated frames and reports the error against the ground truth (stderr).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <waymark/boards/checkerboard.h>
#include <waymark/core/camera.h>
#include <waymark/core/error.h>
#include <waymark/core/rigid3.h>
#include <waymark/core/statistics.h>
#include <waymark/io/frame_source.h>
#include <waymark/sim/renderer.h>

#include "checkerboard_run.h"
#include "commands.h"

namespace waymark::cli {
namespace {

constexpr int kFrames = 90;
constexpr double kFps = 30.0;
constexpr const char* kTargetSpec = "checkerboard:8x5:50mm";  // 9x6 squares: orientation unique

// The board on the kart ahead as this kart's camera sees it at time t: the gap closes from
// 3 m to 0.5 m while the kart weaves (lateral offset and yaw) and its chassis pitches and rolls.
Rigid3 camera_from_board_at(double t_s) {
  const double total_s = (kFrames - 1) / kFps;
  const double progress = t_s / total_s;
  const double distance_m = 3.0 - 2.5 * progress;
  const double weave = std::sin(2 * std::numbers::pi * 0.6 * t_s);
  const Eigen::Vector3d board_in_camera(0.25 * weave * distance_m / 3.0,
                                        0.05 + 0.03 * std::sin(5.0 * t_s), distance_m);
  // A board facing the camera is turned 180 degrees about x (board y up, camera y down); the
  // kart's yaw turns it about the vertical, pitch and roll tilt it.
  const Eigen::Vector3d rpy_deg(180.0 + 8.0 * std::sin(3.1 * t_s), 25.0 * weave,
                                4.0 * std::sin(2.3 * t_s));
  return Rigid3::from_rpy_deg(rpy_deg, board_in_camera);
}

// Renders the sequence frame by frame, as a camera would deliver it.
class DemoSource : public FrameSource {
 public:
  DemoSource(const Camera& camera, const Checkerboard& board) : print_(board.print(40)) {
    scene_.camera = camera;
    scene_.background.kind = Background::Kind::kTexture;
    scene_.background.texture_seed = 7;
    scene_.lighting.gradient = Eigen::Vector2d(0.3, -0.15);
    scene_.lighting.specular_centre_px = Eigen::Vector2d(420, 150);
    scene_.lighting.specular_radius_px = 35;
    scene_.lighting.specular_peak_grey = 90;
    scene_.blur.gaussian_sigma_px = 0.6;
    scene_.noise_sigma_grey = 2.0;
    scene_.targets.push_back({"kart_ahead", print_, Rigid3()});
  }

  std::optional<Frame> next() override {
    if (index_ >= kFrames) return std::nullopt;
    const double t_s = index_ / kFps;
    scene_.targets[0].camera_from_target = camera_from_board_at(t_s);
    const RenderedImage rendered = render(scene_, 1000 + static_cast<std::uint64_t>(index_));
    Frame frame;
    frame.gray = rendered.gray;
    frame.image = rendered.gray;
    frame.index = index_;
    frame.time_s = t_s;
    frame.source = "demo#" + std::to_string(index_);
    ++index_;
    return frame;
  }

 private:
  TargetPrint print_;
  Scene scene_;
  int index_ = 0;
};

// Pose error against the ground truth, relative to the distance for translation.
class PoseErrors {
 public:
  void add(const Rigid3& estimate, const Rigid3& truth) {
    translation_percent_.push_back(100 * (estimate.translation_m() - truth.translation_m()).norm() /
                                   truth.translation_m().norm());
    rotation_deg_.push_back(rotation_angle_between_rad(estimate, truth) * 180 / std::numbers::pi);
  }
  void print(const char* what) const {
    std::fprintf(stderr,
                 "demo: %s vs ground truth: translation error median %.2f %% / max %.2f %% of "
                 "the distance, rotation error median %.2f deg / max %.2f deg\n",
                 what, median(translation_percent_), max(translation_percent_),
                 median(rotation_deg_), max(rotation_deg_));
  }

 private:
  static double max(const std::vector<double>& values) {
    return values.empty() ? std::nan("") : *std::max_element(values.begin(), values.end());
  }
  std::vector<double> translation_percent_;
  std::vector<double> rotation_deg_;
};

}  // namespace

void add_demo_command(CLI::App& app) {
  auto out_dir = std::make_shared<std::string>("waymark_demo");
  CLI::App* cmd = app.add_subcommand(
      "demo",
      "Built-in example: a go-kart closing in on a checkerboard, tracked and checked "
      "against the ground truth");
  cmd->add_option("--out", *out_dir, "folder for the annotated frames (demo_0000.png ...)")
      ->capture_default_str();
  cmd->callback([out_dir] {
    const Camera camera = Camera::from_horizontal_fov_deg(70, 640, 480);
    const Checkerboard board({8, 5}, 0.05);
    DemoSource source(camera, board);
    CheckerboardRunOptions options;
    options.target_spec = kTargetSpec;
    options.camera = camera;
    options.smooth = true;
    options.annotate_dir = *out_dir;

    int detected = 0;
    PoseErrors measured_errors;
    PoseErrors smoothed_errors;
    run_checkerboard(source, board, options, std::cout, [&](const CheckerboardFrameOutcome& o) {
      if (!o.detected) return;
      ++detected;
      const Rigid3 truth = camera_from_board_at(o.time_s);
      measured_errors.add(*o.measured_camera_from_board, truth);
      smoothed_errors.add(*o.camera_from_board, truth);
    });
    std::fprintf(stderr, "demo: %d of %d frames detected, board from 3 m to 0.5 m\n", detected,
                 kFrames);
    measured_errors.print("per-frame pose");
    smoothed_errors.print("smoothed pose ");
    std::fprintf(stderr, "demo: annotated frames in %s/\n", out_dir->c_str());
    if (detected < kFrames) {
      throw Error("the demo lost the board in " + std::to_string(kFrames - detected) +
                  " frames; this is a bug, please report it");
    }
  });
}

}  // namespace waymark::cli
