#include <waymark/sim/scene_file.h>

#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <waymark/core/error.h>
#include <waymark/io/temp_folder_test.h>
#include <waymark/sim/renderer.h>

namespace waymark {
namespace {

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

// A small valid scene; tests break one line of it at a time.
const std::string kSmallScene = R"(camera:
  fx: 150
  fy: 150
  cx: 79.5
  cy: 59.5
  width: 160
  height: 120
targets:
  - name: board
    spec: checkerboard:4x3:20mm
    pose: {translation_m: [0, 0, 0.4], rpy_deg: [180, 0, 0]}
noise_sigma_grey: 1.5
seed: 5
frames:
  - {}
  - poses:
      board: {translation_m: [0.01, 0, 0.45], rvec: [3.0, 0.2, 0]}
)";

std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  std::string out = text;
  out.replace(at, from.size(), to);
  return out;
}

// The FormatError message for parsing `yaml` as "scene.yaml"; empty when it parses.
std::string format_error(const std::string& yaml) {
  try {
    parse_scene_yaml(yaml, "scene.yaml", ".");
  } catch (const FormatError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneFile, ExampleSceneLoads) {
  const SceneSequence sequence = load_scene_file(std::filesystem::path(WAYMARK_SOURCE_DIR) /
                                                 "examples/scenes/checkerboard_walk.yaml");
  const Scene& scene = sequence.scene;
  EXPECT_EQ(scene.camera.width_px(), 640);
  EXPECT_DOUBLE_EQ(scene.camera.fx_px(), 520);
  EXPECT_DOUBLE_EQ(scene.camera.distortion().k1, -0.12);
  ASSERT_EQ(scene.targets.size(), 1u);
  EXPECT_EQ(scene.targets.front().name, "board");
  EXPECT_EQ(scene.targets.front().print.keypoints_in_target.size(), 54u);
  EXPECT_EQ(scene.background.kind, Background::Kind::kTexture);
  EXPECT_EQ(scene.occluders.size(), 1u);
  EXPECT_DOUBLE_EQ(scene.lighting.specular_peak_grey, 120);
  EXPECT_EQ(sequence.seed, 11u);
  ASSERT_EQ(sequence.frame_count(), 3);
  EXPECT_DOUBLE_EQ(sequence.frame(0).targets.front().camera_from_target.translation_m().z(), 0.55);
  EXPECT_DOUBLE_EQ(sequence.frame(1).targets.front().camera_from_target.translation_m().z(), 0.45);
  EXPECT_NEAR(sequence.frame(2).targets.front().camera_from_target.rpy_deg().z(), -12, 1e-9);
}

TEST(SceneFile, SmallSceneParsesPosesBothWays) {
  const SceneSequence sequence = parse_scene_yaml(kSmallScene, "scene.yaml", ".");
  ASSERT_EQ(sequence.frame_count(), 2);
  EXPECT_EQ(sequence.frame_seed(1), 6u);
  const Rigid3 moved = sequence.frame(1).targets.front().camera_from_target;
  EXPECT_LT((moved.rvec() - Eigen::Vector3d(3.0, 0.2, 0)).norm(), 1e-12);
  const Rigid3 first = sequence.frame(0).targets.front().camera_from_target;
  EXPECT_NEAR(first.rpy_deg().x(), 180, 1e-9);
}

TEST(SceneFile, SharpeningAndDownscaleAreReadAndChecked) {
  const SceneSequence sequence = parse_scene_yaml(
      kSmallScene + "sharpening: {amount: 0.8, radius_px: 1.5}\n", "scene.yaml", ".");
  EXPECT_EQ(sequence.scene.sharpening.amount, 0.8);
  EXPECT_EQ(sequence.scene.sharpening.radius_px, 1.5);
  EXPECT_EQ(parse_scene_yaml(kSmallScene + "sharpening: {amount: 0.5}\n", "scene.yaml", ".")
                .scene.sharpening.radius_px,
            Sharpening().radius_px);
  EXPECT_NE(format_error(kSmallScene + "sharpening: {radius_px: 1}\n")
                .find("scene.yaml:18: sharpening.amount: missing"),
            std::string::npos);
  EXPECT_EQ(parse_scene_yaml(kSmallScene + "downscale_factor: 3\n", "scene.yaml", ".")
                .scene.downscale_factor,
            3);
  EXPECT_NE(format_error(kSmallScene + "downscale_factor: 4\n").find("downscale_factor"),
            std::string::npos);
  EXPECT_NE(format_error(kSmallScene + "sharpening: {amount: -1}\n")
                .find("sharpening amount must be in 0..10"),
            std::string::npos);
}

TEST(SceneFile, TypoedKeyNamesTheFieldAndLine) {
  const std::string message = format_error(replaced(kSmallScene, "  fy: 150", "  fyy: 150"));
  EXPECT_NE(message.find("scene.yaml:3: camera.fyy: unknown field"), std::string::npos) << message;
}

TEST(SceneFile, TypoedTopLevelKeyNamesTheLine) {
  const std::string message =
      format_error(replaced(kSmallScene, "noise_sigma_grey: 1.5", "noise_sigma: 1.5"));
  EXPECT_NE(message.find("scene.yaml:12: noise_sigma: unknown field"), std::string::npos)
      << message;
}

TEST(SceneFile, MissingFieldNamesTheFieldAndLine) {
  const std::string message = format_error(replaced(kSmallScene, "  cy: 59.5\n", ""));
  // The line is that of the map missing it (the camera's first field).
  EXPECT_NE(message.find("scene.yaml:2: camera.cy: missing"), std::string::npos) << message;
}

TEST(SceneFile, MissingPoseNamesTheTarget) {
  const std::string message = format_error(
      replaced(kSmallScene, "    pose: {translation_m: [0, 0, 0.4], rpy_deg: [180, 0, 0]}\n", ""));
  EXPECT_NE(message.find("scene.yaml:9: targets[0].pose: missing"), std::string::npos) << message;
}

TEST(SceneFile, BadValuesNameTheFieldAndLine) {
  EXPECT_NE(format_error(replaced(kSmallScene, "fx: 150", "fx: wide"))
                .find("scene.yaml:2: camera.fx: expected a finite number"),
            std::string::npos);
  EXPECT_NE(format_error(replaced(kSmallScene, "checkerboard:4x3:20mm", "checkerboard:4x3:20"))
                .find("scene.yaml:10: targets[0].spec:"),
            std::string::npos);
  EXPECT_NE(format_error(replaced(kSmallScene, "checkerboard:4x3:20mm", "aruco:4"))
                .find("unknown target 'aruco:4'"),
            std::string::npos);
  EXPECT_NE(format_error(replaced(kSmallScene, "rpy_deg: [180, 0, 0]",
                                  "rpy_deg: [180, 0, 0], rvec: [0, 0, 0]"))
                .find("exactly one of rpy_deg or rvec"),
            std::string::npos);
  EXPECT_NE(format_error(replaced(kSmallScene, "      board: {", "      bored: {"))
                .find("scene.yaml:17: frames[1].poses.bored: no target of that name"),
            std::string::npos);
  EXPECT_NE(format_error(kSmallScene + "jpeg_quality: 101\n").find("jpeg_quality"),
            std::string::npos);
}

TEST(SceneFile, InvalidYamlNamesTheLine) {
  const std::string message = format_error(replaced(kSmallScene, "  width: 160", "  width: [160"));
  EXPECT_NE(message.find("scene.yaml:"), std::string::npos) << message;
  EXPECT_NE(message.find("not valid YAML"), std::string::npos) << message;
}

TEST(SceneFile, ImagesBeyondTheRenderersLimitAreRefused) {
  const std::string huge = replaced(replaced(kSmallScene, "  width: 160", "  width: 20000"),
                                    "  height: 120", "  height: 20000");
  const std::string message = format_error(huge);
  EXPECT_NE(message.find("larger than the renderer draws"), std::string::npos) << message;
}

TEST(SceneFile, EmptyFileSaysWhatIsExpected) {
  EXPECT_NE(format_error("").find("scene.yaml: expected a map with fields camera, targets"),
            std::string::npos)
      << format_error("");
}

TEST(SceneFile, MissingFileIsAnIoError) {
  EXPECT_THROW(load_scene_file("/nonexistent/scene.yaml"), IoError);
}

TEST(SceneFile, BackgroundImageIsReadRelativeToTheSceneFile) {
  const TempFolder folder;
  cv::Mat photo(60, 80, CV_8UC1, cv::Scalar(40));
  photo(cv::Rect(0, 0, 40, 60)).setTo(200);
  ASSERT_TRUE(cv::imwrite((folder.path() / "photo.png").string(), photo));
  write_text(folder.path() / "scene.yaml",
             kSmallScene + "background: {kind: image, path: photo.png}\n");
  const SceneSequence sequence = load_scene_file(folder.path() / "scene.yaml");
  EXPECT_EQ(sequence.scene.background.image.cols, 80);
  // Resized to the camera: the left half bright, the right half dark.
  const cv::Mat gray = render(sequence.frame(0), 1).gray;
  EXPECT_NEAR(gray.at<std::uint8_t>(5, 5), 200, 6);
  EXPECT_NEAR(gray.at<std::uint8_t>(5, 155), 40, 6);

  write_text(folder.path() / "missing.yaml",
             kSmallScene + "background: {kind: image, path: nothere.png}\n");
  EXPECT_THROW(load_scene_file(folder.path() / "missing.yaml"), IoError);
}

TEST(SceneFile, RenderSceneFileWritesFramesAndGroundTruth) {
  const TempFolder folder;
  write_text(folder.path() / "scene.yaml", kSmallScene);
  const std::filesystem::path out = folder.path() / "out";
  const RenderSummary summary = render_scene_file(folder.path() / "scene.yaml", out);
  EXPECT_EQ(summary.frames, 2);
  EXPECT_EQ(summary.ground_truth, out / "ground_truth.json");
  // Exactly the frames and the ground truth: no temporary file left behind.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 3);

  std::ifstream in(summary.ground_truth);
  const nlohmann::json truth = nlohmann::json::parse(in);
  EXPECT_EQ(truth.at("image_width"), 160);
  ASSERT_EQ(truth.at("frames").size(), 2u);
  const SceneSequence sequence = load_scene_file(folder.path() / "scene.yaml");
  for (int i = 0; i < 2; ++i) {
    const nlohmann::json& frame = truth.at("frames").at(i);
    EXPECT_EQ(frame.at("index"), i);
    EXPECT_EQ(frame.at("seed"), 5 + i);
    const std::string image = frame.at("image");
    EXPECT_EQ(image, i == 0 ? "frame_0000.png" : "frame_0001.png");
    const RenderedImage expected = render(sequence.frame(i), sequence.frame_seed(i));
    const cv::Mat written = cv::imread((out / image).string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(written.type(), CV_8UC1);
    EXPECT_EQ(cv::countNonZero(written != expected.gray), 0);

    const nlohmann::json& target = frame.at("targets").at(0);
    EXPECT_EQ(target.at("name"), "board");
    ASSERT_EQ(target.at("keypoints_px").size(), 12u);
    ASSERT_EQ(target.at("keypoint_visible").size(), 12u);
    const Eigen::Vector2d first = expected.truth.front().keypoints_px.front();
    EXPECT_DOUBLE_EQ(target.at("keypoints_px").at(0).at(0).get<double>(), first.x());
    EXPECT_DOUBLE_EQ(target.at("keypoints_px").at(0).at(1).get<double>(), first.y());
    const Eigen::Vector3d t = sequence.frame(i).targets.front().camera_from_target.translation_m();
    EXPECT_DOUBLE_EQ(target.at("tvec_m").at(2).get<double>(), t.z());
  }
}

TEST(SceneFile, SeedOverrideChangesTheNoise) {
  const TempFolder folder;
  write_text(folder.path() / "scene.yaml", kSmallScene);
  render_scene_file(folder.path() / "scene.yaml", folder.path() / "a");
  render_scene_file(folder.path() / "scene.yaml", folder.path() / "b", 99);
  const cv::Mat a = cv::imread((folder.path() / "a/frame_0000.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat b = cv::imread((folder.path() / "b/frame_0000.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_GT(cv::countNonZero(a != b), 0);
  std::ifstream in(folder.path() / "b/ground_truth.json");
  EXPECT_EQ(nlohmann::json::parse(in).at("frames").at(0).at("seed"), 99);
}

TEST(SceneFile, FailedRunLeavesOldOutputUntouched) {
  const TempFolder folder;
  write_text(folder.path() / "scene.yaml", kSmallScene);
  const std::filesystem::path out = folder.path() / "out";
  render_scene_file(folder.path() / "scene.yaml", out);
  std::ifstream before_stream(out / "ground_truth.json");
  const std::string before((std::istreambuf_iterator<char>(before_stream)), {});
  // A scene only validation rejects (edge_supersample below supersample) must leave the old
  // output as it was.
  write_text(folder.path() / "bad.yaml", kSmallScene + "edge_supersample: 2\n");
  EXPECT_THROW(render_scene_file(folder.path() / "bad.yaml", out), FormatError);
  std::ifstream after_stream(out / "ground_truth.json");
  const std::string after((std::istreambuf_iterator<char>(after_stream)), {});
  EXPECT_EQ(before, after);
}

}  // namespace
}  // namespace waymark
