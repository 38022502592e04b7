// Runs the waymark binary as a user would and reads what it prints.

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>
#include <waymark/maps/marker_map_file.h>
#include <waymark/markers/family.h>
#include <waymark/sim/charuco_calibration_views.h>

namespace {

namespace fs = std::filesystem;

const fs::path kOpenCvData = "/usr/share/doc/opencv-doc/examples/data";

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("waymark_cli_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ASSERT_TRUE(fs::exists(kOpenCvData / "left01.jpg"))
        << "opencv-doc's sample photos are missing: run scripts/setup.sh";
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun run(const std::string& args) const {
    const fs::path err_file = dir_ / "stderr.txt";
    const std::string command =
        std::string(WAYMARK_CLI_PATH) + " " + args + " 2>" + err_file.string();
    CliRun r;
    FILE* pipe = ::popen(command.c_str(), "r");
    char buffer[4096];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.out.append(buffer, n);
    const int status = ::pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream err(err_file);
    std::stringstream ss;
    ss << err.rdbuf();
    r.err = ss.str();
    return r;
  }

  static std::vector<nlohmann::json> json_lines(const std::string& text) {
    std::vector<nlohmann::json> lines;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) lines.push_back(nlohmann::json::parse(line));
    return lines;
  }

  fs::path dir_;
};

TEST_F(CliTest, DetectOnRealPhotoPrintsOrderedCorners) {
  const CliRun r =
      run("detect --target checkerboard:9x6:25mm " + (kOpenCvData / "left01.jpg").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 1u);
  const auto& frame = lines[0];
  EXPECT_EQ(frame["frame"], 0);
  EXPECT_TRUE(frame["detected"].get<bool>());
  EXPECT_GE(frame["detect_ms"].get<double>(), 0.0);
  ASSERT_EQ(frame["boards"].size(), 1u);
  const auto& board = frame["boards"][0];
  EXPECT_EQ(board["corners_px"].size(), 54u);
  EXPECT_FALSE(board["orientation_ambiguous"].get<bool>());
  EXPECT_EQ(board["centre_px"].size(), 2u);
}

// Numbers are rounded to their unit's meaningful digits (1e-4 px, 1e-6 m) unless
// --full-precision asks for every digit.
TEST_F(CliTest, RecordsRoundNumbersByUnitUnlessFullPrecision) {
  const std::string args = "--camera " + (kOpenCvData / "left_intrinsics.yml").string() +
                           " --target checkerboard:9x6:25mm " +
                           (kOpenCvData / "left01.jpg").string();
  const CliRun rounded = run("pose " + args);
  const CliRun full = run("pose --full-precision " + args);
  ASSERT_EQ(rounded.exit_code, 0) << rounded.err;
  ASSERT_EQ(full.exit_code, 0) << full.err;
  const auto r = json_lines(rounded.out).at(0)["boards"].at(0);
  const auto f = json_lines(full.out).at(0)["boards"].at(0);
  const auto decimals_at_most = [](double value, double scale) {
    return std::abs(value * scale - std::round(value * scale)) < 1e-6;
  };
  bool any_longer = false;
  for (std::size_t i = 0; i < r["corners_px"].size(); ++i) {
    for (int k = 0; k < 2; ++k) {
      const double rv = r["corners_px"][i][k].get<double>();
      const double fv = f["corners_px"][i][k].get<double>();
      EXPECT_TRUE(decimals_at_most(rv, 1e4)) << rv;
      EXPECT_NEAR(rv, fv, 0.5e-4 + 1e-12);
      any_longer = any_longer || !decimals_at_most(fv, 1e4);
    }
  }
  EXPECT_TRUE(any_longer) << "--full-precision keeps the digits beyond 1e-4 px";
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(decimals_at_most(r["tvec_m"][k].get<double>(), 1e6));
    EXPECT_NEAR(r["tvec_m"][k].get<double>(), f["tvec_m"][k].get<double>(), 0.5e-6 + 1e-12);
  }
  EXPECT_LT(rounded.out.size(), full.out.size());
}

TEST_F(CliTest, PoseWithOpenCvCalibrationFileGivesPlausibleDistance) {
  const CliRun r = run("pose --camera " + (kOpenCvData / "left_intrinsics.yml").string() +
                       " --target checkerboard:9x6:25mm " + (kOpenCvData / "left01.jpg").string() +
                       " " + (kOpenCvData / "left02.jpg").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 2u);
  for (const auto& frame : lines) {
    ASSERT_TRUE(frame["detected"].get<bool>());
    const auto& board = frame["boards"][0];
    // OpenCV's sample board (25 mm squares) was photographed at roughly 0.3-0.5 m.
    EXPECT_GT(board["distance_m"].get<double>(), 0.2);
    EXPECT_LT(board["distance_m"].get<double>(), 0.7);
    EXPECT_LT(board["reprojection_rms_px"].get<double>(), 0.5);
    EXPECT_EQ(board["quaternion_wxyz"].size(), 4u);
    EXPECT_EQ(board["rpy_deg"].size(), 3u);
    EXPECT_EQ(board["rvec"].size(), 3u);
    EXPECT_EQ(board["tvec_m"].size(), 3u);
  }
}

TEST_F(CliTest, NoBoardFrameSaysNotDetected) {
  const CliRun r =
      run("detect --target checkerboard:9x6:25mm " + (kOpenCvData / "baboon.jpg").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(lines[0]["detected"].get<bool>());
  EXPECT_TRUE(lines[0]["boards"].empty());
}

TEST_F(CliTest, CsvHasHeaderAndOneRowPerFrame) {
  const CliRun r =
      run("detect --csv --target checkerboard:9x6:25mm " + (kOpenCvData / "left01.jpg").string() +
          " " + (kOpenCvData / "baboon.jpg").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string header, row0, row1;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  EXPECT_EQ(header.rfind("frame,source,time_s,detected", 0), 0u) << header;
  EXPECT_NE(header.find("corner_53_y_px"), std::string::npos);
  EXPECT_NE(row0.find(",true,"), std::string::npos);
  EXPECT_NE(row1.find(",false,"), std::string::npos);
}

TEST_F(CliTest, AnnotatedFramesAreNamedAfterTheirSource) {
  const CliRun r =
      run("detect --target checkerboard:9x6:25mm --annotate " + (dir_ / "ann").string() + " " +
          (kOpenCvData / "left01.jpg").string() + " " + (kOpenCvData / "left02.jpg").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat image = cv::imread((dir_ / "ann" / "left01.png").string());
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 640);
  EXPECT_TRUE(fs::exists(dir_ / "ann" / "left02.png"));
}

TEST_F(CliTest, AnnotatedVideoFramesCarryTheirFrameNumber) {
  // opencv-doc's Megamind.avi has 270 frames.
  const CliRun r = run("detect --family apriltag_36h11 --annotate " + (dir_ / "ann").string() +
                       " " + (kOpenCvData / "Megamind.avi").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"Megamind_0000.png", "Megamind_0100.png", "Megamind_0269.png"}) {
    EXPECT_TRUE(fs::exists(dir_ / "ann" / name)) << name;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "ann"), fs::directory_iterator{}), 270);
}

TEST_F(CliTest, AnnotatedFramesOfOneNameBothKept) {
  // Two inputs with one stem (x.png in two folders) give x.png and x-1.png (the frame index).
  const cv::Mat photo = cv::imread((kOpenCvData / "left01.jpg").string());
  fs::create_directories(dir_ / "a");
  fs::create_directories(dir_ / "b");
  ASSERT_TRUE(cv::imwrite((dir_ / "a" / "x.png").string(), photo));
  ASSERT_TRUE(cv::imwrite((dir_ / "b" / "x.png").string(), photo));
  const CliRun r =
      run("detect --target checkerboard:9x6:25mm --annotate " + (dir_ / "ann").string() + " " +
          (dir_ / "a" / "x.png").string() + " " + (dir_ / "b" / "x.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "ann" / "x.png"));
  EXPECT_TRUE(fs::exists(dir_ / "ann" / "x-1.png"));
}

TEST_F(CliTest, AnnotatingIntoTheInputFolderNeverOverwritesAnInput) {
  const cv::Mat photo = cv::imread((kOpenCvData / "left01.jpg").string());
  ASSERT_TRUE(cv::imwrite((dir_ / "in.png").string(), photo));
  const auto before = fs::file_size(dir_ / "in.png");
  const CliRun r = run("detect --target checkerboard:9x6:25mm --annotate " + dir_.string() + " " +
                       (dir_ / "in.png").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("would overwrite the input"), std::string::npos) << r.err;
  EXPECT_EQ(fs::file_size(dir_ / "in.png"), before);
  EXPECT_EQ(cv::norm(cv::imread((dir_ / "in.png").string()), photo, cv::NORM_INF), 0);
}

TEST_F(CliTest, BadInputFailsWithAMessage) {
  const std::string photo = (kOpenCvData / "left01.jpg").string();
  struct Case {
    std::string args;
    std::string message_part;
  };
  const std::vector<Case> cases = {
      {"detect --target checkerboard:9x6:25mm /nonexistent/image.png", "/nonexistent/image.png"},
      {"detect --target checkerboard:1x6:25mm " + photo, "2x2"},
      {"detect --target checkerboard:9x6:25 " + photo, "unit"},
      {"pose --camera /nonexistent.yml --target checkerboard:9x6:25mm " + photo,
       "/nonexistent.yml"},
      {"detect --family apriltag_99h1 " + photo, "apriltag_36h11"},
      {"detect --family apriltag_36h11 --target checkerboard:9x6:25mm " + photo, "excludes"},
      {"detect " + photo, "--family"},
      {"nosuchcommand", ""},
  };
  for (const Case& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.err.find(c.message_part), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.find("terminate"), std::string::npos) << r.err;
  }
}

// The example scene's three markers of three families, rendered, then found in one pass with
// the ids and corners of the ground truth.
TEST_F(CliTest, DetectFindsMarkersOfSeveralFamiliesInOnePass) {
  const fs::path scene = fs::path(WAYMARK_SOURCE_DIR) / "examples/scenes/markers_desk.yaml";
  const CliRun rendered = run("render " + scene.string() + " -o " + (dir_ / "desk").string());
  ASSERT_EQ(rendered.exit_code, 0) << rendered.err;
  const CliRun r =
      run("detect --family apriltag_36h11 --family aruco_6x6_250 --family "
          "apriltag_41h12 " +
          (dir_ / "desk").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 2u);
  nlohmann::json truth;
  std::ifstream(dir_ / "desk" / "ground_truth.json") >> truth;
  const std::map<std::string, std::pair<std::string, int>> expected = {
      {"tag36h11_7", {"apriltag_36h11", 7}},
      {"aruco6x6_42", {"aruco_6x6_250", 42}},
      {"tag41h12_100", {"apriltag_41h12", 100}}};
  for (std::size_t f = 0; f < lines.size(); ++f) {
    const auto& markers = lines[f]["markers"];
    EXPECT_TRUE(lines[f]["detected"].get<bool>());
    ASSERT_EQ(markers.size(), 3u) << "frame " << f;
    for (const auto& target : truth["frames"][f]["targets"]) {
      const auto& [family, id] = expected.at(target["name"].get<std::string>());
      const auto found = std::find_if(markers.begin(), markers.end(), [&](const auto& m) {
        return m["family"] == family && m["id"] == id;
      });
      ASSERT_NE(found, markers.end()) << family << " " << id << " in frame " << f;
      EXPECT_EQ((*found)["hamming"], 0);
      for (int k = 0; k < 4; ++k) {
        const double dx =
            (*found)["corners_px"][k][0].get<double>() - target["keypoints_px"][k][0].get<double>();
        const double dy =
            (*found)["corners_px"][k][1].get<double>() - target["keypoints_px"][k][1].get<double>();
        EXPECT_LT(std::hypot(dx, dy), 0.5) << family << " corner " << k << " frame " << f;
      }
    }
  }
  // CSV: a header and one row per marker.
  const CliRun csv =
      run("detect --csv --family apriltag_36h11 --family aruco_6x6_250 --family "
          "apriltag_41h12 " +
          (dir_ / "desk").string());
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 1 + 6);
  EXPECT_EQ(csv.out.rfind("frame,source,time_s,detected,detect_ms,family,id,hamming,margin,", 0),
            0u);
}

// pose --target marker:FAMILY:SIDE: every marker of the family with its pose, the other solution,
// the ambiguity and the standard deviations; the rendered truth within them. border= gives the
// same marker as its printed side.
TEST_F(CliTest, PoseOfEveryMarkerOfAFamilyMatchesTheRenderedTruth) {
  const fs::path scene = fs::path(WAYMARK_SOURCE_DIR) / "examples/scenes/markers_desk.yaml";
  ASSERT_EQ(run("render " + scene.string() + " -o " + (dir_ / "desk").string()).exit_code, 0);
  const std::string camera =
      (fs::path(WAYMARK_SOURCE_DIR) / "examples/scenes/markers_desk_camera.yml").string();
  nlohmann::json truth;
  std::ifstream(dir_ / "desk" / "ground_truth.json") >> truth;
  struct Case {
    std::string target;
    std::string truth_name;
  };
  for (const Case& c : {Case{"marker:apriltag_36h11:80mm", "tag36h11_7"},
                        Case{"marker:aruco_6x6_250:printed=60mm", "aruco6x6_42"},
                        Case{"marker:apriltag_41h12:border=50mm", "tag41h12_100"}}) {
    const CliRun r = run("pose --camera " + camera + " --target " + c.target + " --annotate " +
                         (dir_ / "ann").string() + " " + (dir_ / "desk").string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto lines = json_lines(r.out);
    ASSERT_EQ(lines.size(), 2u);
    for (std::size_t f = 0; f < lines.size(); ++f) {
      EXPECT_GE(lines[f]["detect_ms"].get<double>(), 0.0);
      EXPECT_GE(lines[f]["solve_ms"].get<double>(), 0.0);
      ASSERT_EQ(lines[f]["markers"].size(), 1u) << c.target << " frame " << f;
      const auto& m = lines[f]["markers"][0];
      const auto target =
          std::find_if(truth["frames"][f]["targets"].begin(), truth["frames"][f]["targets"].end(),
                       [&](const auto& t) { return t["name"] == c.truth_name; });
      ASSERT_NE(target, truth["frames"][f]["targets"].end());
      for (int k = 0; k < 3; ++k) {
        // Within 3 sigma of the truth (sigma_mm holds 0.1 px corners; these are better).
        EXPECT_NEAR(m["tvec_m"][k].get<double>(), (*target)["tvec_m"][k].get<double>(),
                    3e-3 * m["sigma_mm"][k].get<double>())
            << c.target << " frame " << f << " axis " << k;
      }
      EXPECT_EQ(m["rvec"].size(), 3u);
      EXPECT_EQ(m["quaternion_wxyz"].size(), 4u);
      EXPECT_GT(m["distance_m"].get<double>(), 0.5);
      EXPECT_LT(m["reprojection_rms_px"].get<double>(), 0.2);
      EXPECT_GT(m["alternative"]["reprojection_rms_px"].get<double>(),
                m["reprojection_rms_px"].get<double>());
      EXPECT_EQ(m["alternative"]["tvec_m"].size(), 3u);
      EXPECT_FALSE(m["ambiguous"].get<bool>()) << "0.6-1 m, 55-100 px, tilted 15-45 degrees";
      EXPECT_LT(m["ambiguity_ratio"].get<double>(), 0.1);
      EXPECT_EQ(m["sigma_deg"].size(), 3u);
      EXPECT_GT(m["sigma_along_ray_mm"].get<double>(), 0.0);
    }
    EXPECT_TRUE(fs::exists(dir_ / "ann" / "frame_0001.png"));
  }
  // CSV: the detection columns, then the pose's, one row per marker and frame.
  const CliRun csv = run("pose --csv --camera " + camera + " --target marker:apriltag_36h11:80mm " +
                         (dir_ / "desk").string());
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 1 + 2);
  EXPECT_EQ(csv.out.rfind("frame,source,time_s,detected,detect_ms,solve_ms,family,id,hamming,"
                          "margin,rvec_x,",
                          0),
            0u);
  EXPECT_NE(csv.out.find(",ambiguous,ambiguity_ratio,sigma_x_mm,"), std::string::npos);

  // --corner-sigma: the standard deviations scale with the corner noise assumed (these corners'
  // own residual is far below both).
  const auto sigma_z_mm = [&](const std::string& option) {
    const CliRun r = run("pose " + option + " --camera " + camera +
                         " --target marker:apriltag_36h11:80mm " + (dir_ / "desk").string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json_lines(r.out).at(0)["markers"].at(0)["sigma_mm"][2].get<double>();
  };
  EXPECT_NEAR(sigma_z_mm("--corner-sigma 0.3"), 3 * sigma_z_mm(""), 0.01);
}

// A marker target the pose cannot use: "error: " naming the spec and what is wrong, exit 2,
// nothing on stdout.
TEST_F(CliTest, BadMarkerTargetsAreUsageErrors) {
  const std::string camera_and_photo = " --camera " +
                                       (kOpenCvData / "left_intrinsics.yml").string() + " " +
                                       (kOpenCvData / "left01.jpg").string();
  struct Case {
    std::string args;
    std::string message_part;
  };
  for (const Case& c : {
           Case{"pose --target marker:apriltag_36h11:80",
                "'marker:apriltag_36h11:80': length '80': no unit"},
           Case{"pose --target marker:apriltag_99h1:80mm", "unknown marker family 'apriltag_99h1'"},
           Case{"pose --target marker:apriltag_36h11:7:80mm", "it names an id"},
           Case{"pose --target marker:apriltag_41h12:side=50mm", "neither printed= nor border="},
           Case{"pose --smooth --target marker:apriltag_36h11:80mm",
                "--smooth filters a checkerboard's pose"},
           Case{"pose --corner-sigma 0 --target marker:apriltag_36h11:80mm", "--corner-sigma"},
           Case{"pose --corner-sigma 0.2 --target checkerboard:9x6:25mm",
                "--corner-sigma is for marker targets"},
       }) {
    const CliRun r = run(c.args + camera_and_photo);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message_part), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args << "\n" << r.out;
  }
}

// The A4 sheet of six markers (examples/scenes/a4_map.yaml) located by its map: the joint pose
// of the truth's camera_from_map in both frames, every marker used in the first, and in the
// second the marker the scene moved rejected with its metadata while the pose stays right.
TEST_F(CliTest, PoseInAMarkerMapMatchesTheRenderedTruthAndRejectsTheMovedMarker) {
  const fs::path source = WAYMARK_SOURCE_DIR;
  ASSERT_EQ(run("render " + (source / "examples/scenes/a4_map.yaml").string() + " -o " +
                (dir_ / "a4").string())
                .exit_code,
            0);
  const CliRun r =
      run("pose --camera " + (source / "examples/scenes/markers_desk_camera.yml").string() +
          " --target " + (source / "examples/maps/a4_six_markers.yaml").string() + " --annotate " +
          (dir_ / "ann").string() + " " + (dir_ / "a4").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 2u);
  // The scene file's camera_from_map: translation [0.01, -0.005, 0.42].
  const double truth_tvec_m[] = {0.01, -0.005, 0.42};
  for (std::size_t f = 0; f < lines.size(); ++f) {
    const auto& record = lines[f];
    ASSERT_TRUE(record["detected"].get<bool>()) << record;
    EXPECT_GE(record["detect_ms"].get<double>(), 0.0);
    EXPECT_GE(record["solve_ms"].get<double>(), 0.0);
    const auto& map = record["map"];
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(map["tvec_m"][k].get<double>(), truth_tvec_m[k], 3e-4) << "frame " << f;
    }
    EXPECT_EQ(map["rvec"].size(), 3u);
    EXPECT_EQ(map["quaternion_wxyz"].size(), 4u);
    EXPECT_EQ(map["camera_in_map_m"].size(), 3u);
    EXPECT_NEAR(map["distance_m"].get<double>(), 0.42, 1e-3);
    EXPECT_LT(map["reprojection_rms_px"].get<double>(), 0.2);
    EXPECT_FALSE(map["ambiguous"].get<bool>());
    EXPECT_GT(map["sigma_along_ray_mm"].get<double>(), 0.0);
    EXPECT_TRUE(record["markers_not_in_map"].empty());
  }
  EXPECT_EQ(lines[0]["map"]["markers_used"].size(), 6u);
  EXPECT_TRUE(lines[0]["map"]["markers_rejected"].empty());
  EXPECT_EQ(lines[0]["map"]["markers_used"][0]["metadata"]["station"], "sheet A4");
  const auto& second = lines[1]["map"];
  EXPECT_EQ(second["markers_used"].size(), 5u);
  ASSERT_EQ(second["markers_rejected"].size(), 1u);
  const auto& rejected = second["markers_rejected"][0];
  EXPECT_EQ(rejected["id"], 5);
  EXPECT_EQ(rejected["family"], "apriltag_36h11");
  EXPECT_EQ(rejected["metadata"]["bay"], "7");
  EXPECT_GT(rejected["reprojection_rms_px"].get<double>(), 10.0);  // 20 mm at 0.42 m
  EXPECT_TRUE(fs::exists(dir_ / "ann" / "frame_0001.png"));
  // The map's points, projected: where the scene's true camera_from_map puts them, through the
  // camera's distortion (the pose is good to 0.3 mm at 0.42 m: about 0.4 px).
  const waymark::Camera camera(560, 560, 319.5, 239.5, 640, 480, waymark::Distortion{-0.05, 0.01});
  const waymark::Rigid3 camera_from_map =
      waymark::Rigid3::from_rpy_deg({200, 12, 4}, Eigen::Vector3d(0.01, -0.005, 0.42));
  for (const auto& line : lines) {
    const auto& points = line["map"]["points"];
    ASSERT_EQ(points.size(), 2u) << line;
    EXPECT_EQ(points[0]["name"], "sheet centre");
    EXPECT_EQ(points[1]["name"], "dock");
    const Eigen::Vector3d in_map[] = {{0, 0, 0}, {0, -0.14, 0}};
    for (int p = 0; p < 2; ++p) {
      const Eigen::Vector2d truth_px = *camera.project(camera_from_map * in_map[p]);
      EXPECT_NEAR(points[p]["position_px"][0].get<double>(), truth_px.x(), 0.5) << points[p];
      EXPECT_NEAR(points[p]["position_px"][1].get<double>(), truth_px.y(), 0.5) << points[p];
    }
  }

  // CSV: one row per marker and frame, each with its status and metadata.
  const CliRun csv =
      run("pose --csv --camera " + (source / "examples/scenes/markers_desk_camera.yml").string() +
          " --target " + (source / "examples/maps/a4_six_markers.yaml").string() + " " +
          (dir_ / "a4").string());
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 1 + 6 + 6);
  EXPECT_EQ(csv.out.rfind("frame,source,time_s,detected,detect_ms,solve_ms,rvec_x,", 0), 0u);
  EXPECT_NE(csv.out.find(",apriltag_36h11,5,rejected,"), std::string::npos) << csv.out;
  EXPECT_NE(
      csv.out.find(R"("{""bay"":""7"",""corner"":""bottom right"",""station"":""sheet A4""}")"),
      std::string::npos)
      << csv.out;
}

// A map the pose cannot use: "error: " naming the file, its line and what is wrong, exit 2 (a
// file that cannot be read: exit 1), nothing on stdout.
TEST_F(CliTest, BadMarkerMapsAreRefusedWithTheirLine) {
  const std::string camera_and_photo = " --camera " +
                                       (kOpenCvData / "left_intrinsics.yml").string() + " " +
                                       (kOpenCvData / "left01.jpg").string();
  const std::string marker =
      "  - family: apriltag_36h11\n"
      "    id: 1\n"
      "    side_m: 0.05\n"
      "    map_from_marker: {translation_m: [0, 0, 0], quaternion_wxyz: [1, 0, 0, 0]}\n";
  struct Case {
    std::string name;
    std::string yaml;
    int exit_code;
    std::string message_part;
  };
  for (const Case& c : {
           Case{"family.yaml", "markers:\n" + marker + "  - family: apriltag_99h9\n", 2,
                "family.yaml:6: markers[1].family: unknown marker family 'apriltag_99h9'"},
           Case{"duplicate.yaml", "markers:\n" + marker + marker, 2,
                "duplicate.yaml:7: markers[1].id: apriltag_36h11 id 1 is already in the map"},
           Case{"missing.yaml", "", 1, "cannot open map file"},
       }) {
    const fs::path file = dir_ / c.name;
    if (!c.yaml.empty()) std::ofstream(file) << c.yaml;
    const CliRun r = run("pose --target " + file.string() + camera_and_photo);
    EXPECT_EQ(r.exit_code, c.exit_code) << c.name << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << c.name << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message_part), std::string::npos) << c.name << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.name << "\n" << r.out;
  }
}

// A ChArUco board rendered whole and partly out of view: its joint pose matches the truth, with
// OpenCV's corner ids and the markers used.
TEST_F(CliTest, PoseOfAChArUcoBoardMatchesTheRenderedTruth) {
  const fs::path scene = fs::path(WAYMARK_SOURCE_DIR) / "examples/scenes/charuco_desk.yaml";
  ASSERT_EQ(run("render " + scene.string() + " -o " + (dir_ / "views").string()).exit_code, 0);
  nlohmann::json truth;
  std::ifstream(dir_ / "views" / "ground_truth.json") >> truth;
  const std::string camera =
      (fs::path(WAYMARK_SOURCE_DIR) / "examples/scenes/markers_desk_camera.yml").string();
  const CliRun r =
      run("pose --camera " + camera + " --target charuco:5x7:40mm:20mm:aruco_6x6_250 --annotate " +
          (dir_ / "ann").string() + " " + (dir_ / "views").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 2u);
  for (std::size_t f = 0; f < lines.size(); ++f) {
    EXPECT_TRUE(lines[f]["detected"].get<bool>());
    EXPECT_GE(lines[f]["detect_ms"].get<double>(), 0.0);
    EXPECT_GE(lines[f]["solve_ms"].get<double>(), 0.0);
    ASSERT_EQ(lines[f]["boards"].size(), 1u);
    const auto& board = lines[f]["boards"][0];
    ASSERT_TRUE(board["solved"].get<bool>());
    const auto& pose = board["camera_from_board"];
    const auto& target = truth["frames"][f]["targets"][0];
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(pose["tvec_m"][k].get<double>(), target["tvec_m"][k].get<double>(), 2e-3)
          << "frame " << f << " axis " << k;
    }
    EXPECT_EQ(pose["quaternion_wxyz"].size(), 4u);
    EXPECT_LT(pose["reprojection_rms_px"].get<double>(), 0.2);
    EXPECT_GT(board["alternative"]["reprojection_rms_px"].get<double>(),
              pose["reprojection_rms_px"].get<double>());
    EXPECT_TRUE(board["markers_rejected"].empty());
    EXPECT_EQ(board["corners_used"].get<std::size_t>(), board["corners"].size());
  }
  // Whole: all 24 inner corners with ids 0..23 and all 17 markers; partly out of view: fewer.
  const auto& whole = lines[0]["boards"][0];
  ASSERT_EQ(whole["corners"].size(), 24u);
  for (int id = 0; id < 24; ++id) EXPECT_EQ(whole["corners"][id]["id"].get<int>(), id);
  EXPECT_EQ(whole["markers_used"].size(), 17u);
  const auto& part = lines[1]["boards"][0];
  EXPECT_LT(part["corners"].size(), 24u);
  EXPECT_GE(part["corners"].size(), 6u);
  EXPECT_TRUE(fs::exists(dir_ / "ann" / "frame_0001.png"));
}

// A board spec the pose cannot use: "error: " naming the spec and what is wrong, exit 2.
TEST_F(CliTest, BadBoardTargetsAreUsageErrors) {
  const std::string camera_and_photo = " --camera " +
                                       (kOpenCvData / "left_intrinsics.yml").string() + " " +
                                       (kOpenCvData / "left01.jpg").string();
  struct Case {
    std::string args;
    std::string message_part;
  };
  for (const Case& c : {
           Case{"pose --target charuco:5x7:40:20mm:aruco_6x6_250", "length '40': no unit"},
           Case{"pose --target charuco:1x7:40mm:20mm:aruco_6x6_250", "at least 2x2 squares"},
           Case{"pose --target charuco:5x7:40mm:40mm:aruco_6x6_250", "smaller than square_m"},
           Case{"pose --target charuco:10x11:40mm:30mm:aruco_4x4_50", "too few for the 55"},
           Case{"pose --target grid:8x8:40mm:10mm:aruco_4x4_50", "too few for the 64"},
           Case{"pose --target grid:5x7:40mm:aruco_4x4_50", "expected grid:COLSxROWS"},
           Case{"pose --csv --target charuco:5x7:40mm:20mm:aruco_6x6_250", "gives JSON lines"},
       }) {
    const CliRun r = run(c.args + camera_and_photo);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message_part), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args << "\n" << r.out;
  }
}

// A grid board given by its board file: a scene names the file as its target (rendered by the
// renderer's grid print), and pose --target BOARD.yaml finds the board where the scene put it.
TEST_F(CliTest, PoseOfAGridBoardFileMatchesTheRenderedTruth) {
  const fs::path source = WAYMARK_SOURCE_DIR;
  const fs::path board_file = source / "examples/boards/a4_grid.yaml";
  const fs::path scene = dir_ / "grid_scene.yaml";
  std::ofstream(scene) << "camera: {fx: 560, fy: 560, cx: 319.5, cy: 239.5, width: 640, height: "
                          "480, distortion: [-0.05, 0.01, 0, 0, 0]}\n"
                          "targets:\n"
                          "  - {name: grid, spec: \""
                       << board_file.string()
                       << "\", pose: {translation_m: [0.01, -0.005, 0.42], rpy_deg: [200, 12, "
                          "4]}}\n"
                          "background: {kind: texture, grey: 120, seed: 4}\n"
                          "noise_sigma_grey: 2.0\n";
  const CliRun render = run("render " + scene.string() + " -o " + (dir_ / "views").string());
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const CliRun r =
      run("pose --camera " + (source / "examples/scenes/markers_desk_camera.yml").string() +
          " --target " + board_file.string() + " " + (dir_ / "views").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 1u);
  ASSERT_EQ(lines[0]["boards"].size(), 1u);
  const auto& board = lines[0]["boards"][0];
  ASSERT_TRUE(board["solved"].get<bool>()) << lines[0];
  EXPECT_EQ(board["markers_used"].size(), 6u);
  const double truth_tvec_m[] = {0.01, -0.005, 0.42};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(board["camera_from_board"]["tvec_m"][k].get<double>(), truth_tvec_m[k], 1e-3)
        << "axis " << k;
  }
}

// A board file that cannot be used: "error: " naming the file, its line and what is wrong, exit 2
// (a file that cannot be read: exit 1), nothing written.
TEST_F(CliTest, BadBoardFilesAreRefusedWithTheirLine) {
  const std::string camera_and_photo = " --camera " +
                                       (kOpenCvData / "left_intrinsics.yml").string() + " " +
                                       (kOpenCvData / "left01.jpg").string();
  const std::string head = "type: grid\ncols: 3\nrows: 2\n";
  struct Case {
    std::string name;
    std::string yaml;
    std::string message_part;
  };
  for (const Case& c : {
           Case{"missing.yaml", head + "marker_m: 0.05\nfamily: apriltag_36h11\n",
                "missing.yaml:1: gap_m: missing"},
           Case{"units.yaml", head + "marker_m: 0.05\ngap_m: 20mm\nfamily: apriltag_36h11\n",
                "units.yaml:5: gap_m: '20mm' is not a number; lengths in board files are in "
                "metres"},
           Case{"type.yaml", "type: hexagon\n", "type.yaml:1: type: 'hexagon' is no board type"},
       }) {
    const fs::path file = dir_ / c.name;
    std::ofstream(file) << c.yaml;
    for (const std::string& args :
         {"pose --target " + file.string() + camera_and_photo,
          "print --target " + file.string() + " -o " + (dir_ / "board.svg").string()}) {
      const CliRun r = run(args);
      EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
      EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << args << "\n" << r.err;
      EXPECT_NE(r.err.find(c.message_part), std::string::npos) << args << "\n" << r.err;
      EXPECT_TRUE(r.out.empty()) << args << "\n" << r.out;
    }
  }
  EXPECT_FALSE(fs::exists(dir_ / "board.svg"));
}

// A frame that cannot be read, whether it is the only input or one file of a folder, gets a
// record with "error" in its place; the run goes on and exits 3. libjpeg's own words reach the
// record, not the terminal.
TEST_F(CliTest, UnreadableFramesAreRecordedAndTheRunGoesOn) {
  const fs::path folder = dir_ / "frames";
  fs::create_directories(folder);
  std::ifstream in(kOpenCvData / "left01.jpg", std::ios::binary);
  const std::string jpeg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(folder / "a_whole.jpg", std::ios::binary) << jpeg;
  std::ofstream(folder / "b_cut.jpg", std::ios::binary) << jpeg.substr(0, 2048);
  std::ofstream(folder / "c_text.jpg") << "this is not a jpeg";
  std::ofstream(folder / "d_whole.jpg", std::ios::binary) << jpeg;

  for (const std::string& what :
       {std::string("--target checkerboard:9x6:25mm"), std::string("--family apriltag_36h11")}) {
    const CliRun r = run("detect " + what + " " + folder.string());
    EXPECT_EQ(r.exit_code, 3) << what << "\n" << r.err;
    const auto lines = json_lines(r.out);
    ASSERT_EQ(lines.size(), 4u) << what;
    EXPECT_FALSE(lines[0].contains("error")) << lines[0];
    EXPECT_NE(lines[1]["error"].get<std::string>().find("Premature end of JPEG file"),
              std::string::npos)
        << lines[1];
    EXPECT_NE(lines[2]["error"].get<std::string>().find("c_text.jpg"), std::string::npos)
        << lines[2];
    EXPECT_FALSE(lines[3].contains("error")) << lines[3];
    EXPECT_FALSE(lines[1]["detected"].get<bool>());
    EXPECT_EQ(r.err.find("Premature end"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("error: 2 frames could not be read"), std::string::npos) << r.err;
  }
  // The checkerboard is found in the whole frames on either side of the broken ones.
  const CliRun board = run("detect --target checkerboard:9x6:25mm " + folder.string());
  const auto lines = json_lines(board.out);
  EXPECT_TRUE(lines.at(0)["detected"].get<bool>());
  EXPECT_TRUE(lines.at(3)["detected"].get<bool>());

  // One broken file alone: the same record, the same exit code.
  const CliRun alone =
      run("detect --target checkerboard:9x6:25mm " + (folder / "b_cut.jpg").string());
  EXPECT_EQ(alone.exit_code, 3) << alone.err;
  ASSERT_EQ(json_lines(alone.out).size(), 1u);
  EXPECT_TRUE(json_lines(alone.out)[0].contains("error"));

  // CSV keeps one row per frame, the message in the last column.
  const CliRun csv = run("detect --csv --family apriltag_36h11 " + folder.string());
  EXPECT_EQ(csv.exit_code, 3);
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 1 + 4) << csv.out;
  EXPECT_NE(csv.out.find(",error\n"), std::string::npos) << csv.out;
}

// pose and check-calibration refuse a camera of another image size alike: the same message and
// exit code, and check-calibration before detecting anything (no progress line).
TEST_F(CliTest, CameraOfAnotherImageSizeIsRefused) {
  cv::Mat big;
  cv::resize(cv::imread((kOpenCvData / "left01.jpg").string()), big, cv::Size(1280, 960));
  const fs::path image = dir_ / "big.png";
  cv::imwrite(image.string(), big);
  const std::string camera = "--camera " + (kOpenCvData / "left_intrinsics.yml").string();
  for (const std::string verb_and_target :
       {"pose --target checkerboard:9x6:25mm", "pose --target marker:apriltag_36h11:80mm",
        "check-calibration --target checkerboard:9x6:25mm"}) {
    const std::string verb = verb_and_target.substr(0, verb_and_target.find(' '));
    const CliRun r = run(verb_and_target + " " + camera + " " + image.string());
    EXPECT_EQ(r.exit_code, 2) << verb;
    EXPECT_EQ(r.err.rfind("error: the camera file is for 640x480 images but", 0), 0u)
        << verb << ": " << r.err;
    EXPECT_EQ(r.err.find("detecting:"), std::string::npos) << verb << ": " << r.err;
  }
}

// `--family F a.png b.png`: each repeatable option takes one value, the rest stay inputs.
TEST_F(CliTest, SeveralInputsAfterARepeatableOption) {
  const std::string photos =
      (kOpenCvData / "left01.jpg").string() + " " + (kOpenCvData / "left02.jpg").string();
  for (const std::string& args :
       {"detect --family apriltag_36h11 " + photos,
        "detect --family apriltag_36h11 --family aruco_6x6_250 " + photos,
        "detect " + (kOpenCvData / "left01.jpg").string() + " --family apriltag_36h11 " +
            (kOpenCvData / "left02.jpg").string()}) {
    const CliRun r = run(args);
    ASSERT_EQ(r.exit_code, 0) << args << "\n" << r.err;
    const auto lines = json_lines(r.out);
    ASSERT_EQ(lines.size(), 2u) << args;
    EXPECT_NE(lines[0]["source"].get<std::string>().find("left01.jpg"), std::string::npos);
    EXPECT_NE(lines[1]["source"].get<std::string>().find("left02.jpg"), std::string::npos);
  }
}

// Usage errors: "error: " first, the option as the user typed it, exit 2, nothing on stdout.
TEST_F(CliTest, UsageErrorsNameWhatTheUserTyped) {
  const std::string photo = (kOpenCvData / "left01.jpg").string();
  const std::string camera = (kOpenCvData / "left_intrinsics.yml").string();
  struct Case {
    std::string args;
    std::string message_part;
  };
  const std::vector<Case> cases = {
      {"detect --family apriltag_36h11 --threads 0 " + photo, "--threads: must be 1 to 256"},
      {"detect --family apriltag_36h11 --decimate 9 " + photo, "--decimate: must be 1 to 8"},
      {"calibrate --target checkerboard:9x6:25mm --every 0 -o " + (dir_ / "c.yml").string() + " " +
           photo,
       "--every: must be at least 1"},
      {"check-calibration --camera " + camera + " --target checkerboard:9x6:25mm --every -2 " +
           photo,
       "--every: must be at least 1"},
      {"print --target marker:apriltag_36h11:0:50mm --dpi 5 -o " + (dir_ / "m.png").string(),
       "--dpi: must be 10 to 4800"},
      {"detect --target checkerboard:9x6:1e400mm " + photo, "out of range"},
      {"print --target checkerboard:100000x100000:25mm -o " + (dir_ / "m.png").string(),
       "at most 256 inner corners a side"},
      {"print --target marker:apriltag_36h11:0:25m -o " + (dir_ / "m.png").string(),
       "larger than waymark writes"},
      {"detect --nosuchoption --family apriltag_36h11 " + photo, "--nosuchoption"},
      {"pose --camera " + photo + " --target checkerboard:9x6:25mm " + photo, "not a text file"},
      {"locate --help", "unknown command 'locate'; the commands are detect, pose, render"},
      {"locate", "unknown command 'locate'"},
  };
  for (const Case& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message_part), std::string::npos) << c.args << "\n" << r.err;
    for (const char ch : r.err) {
      EXPECT_TRUE(ch == '\n' || static_cast<unsigned char>(ch) >= 0x20) << c.args << ": " << r.err;
    }
    EXPECT_TRUE(r.out.empty()) << c.args << "\n" << r.out;
  }
  EXPECT_FALSE(fs::exists(dir_ / "c.yml"));
  EXPECT_FALSE(fs::exists(dir_ / "m.png"));
}

TEST_F(CliTest, CalibratingFromACameraNeedsAnEnd) {
  for (const std::string& verb :
       {"calibrate -o " + (dir_ / "c.yml").string(),
        "check-calibration --camera " + (kOpenCvData / "left_intrinsics.yml").string()}) {
    const CliRun r = run(verb + " --target checkerboard:9x6:25mm camera:63");
    EXPECT_EQ(r.exit_code, 2) << verb << "\n" << r.err;
    EXPECT_NE(r.err.find("camera:63 never ends: give --views N"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "c.yml"));
  // With --views the camera is opened (none is connected here): a device error, not a hang.
  const CliRun r = run("calibrate -o " + (dir_ / "c.yml").string() +
                       " --views 20 --target checkerboard:9x6:25mm camera:63");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("camera:63 cannot be opened"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("WARN"), std::string::npos) << "OpenCV's own log leaked: " << r.err;
}

TEST_F(CliTest, HelpGivesInputsUnitsDefaultsAndRanges) {
  const CliRun calibrate = run("calibrate --help");
  EXPECT_NE(calibrate.out.find("camera:N"), std::string::npos) << calibrate.out;
  EXPECT_NE(calibrate.out.find("--views"), std::string::npos) << calibrate.out;
  for (const char* verb : {"detect", "pose", "print", "calibrate", "check-calibration"}) {
    const CliRun r = run(std::string(verb) + " --help");
    EXPECT_EQ(r.exit_code, 0) << verb;
    EXPECT_NE(r.out.find("25mm, 2.5cm or 0.025m"), std::string::npos) << verb << "\n" << r.out;
  }
  const CliRun detect = run("detect --help");
  EXPECT_NE(detect.out.find("--decimate INT:1-8=1"), std::string::npos) << detect.out;
  EXPECT_NE(detect.out.find("--threads INT:1-256=1"), std::string::npos) << detect.out;
  const CliRun print = run("print --help");
  EXPECT_NE(print.out.find("--dpi INT:10-4800=300"), std::string::npos) << print.out;
}

TEST_F(CliTest, VersionIsPrinted) {
  const CliRun r = run("--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("waymark 0.", 0), 0u) << r.out;
}

TEST_F(CliTest, PrintWritesAMarkerAtExactSize) {
  const fs::path svg = dir_ / "marker.svg";
  const CliRun r = run("print --target marker:aruco_4x4_50:0:50mm -o " + svg.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(svg);
  std::stringstream text;
  text << in.rdbuf();
  // 50 mm of marker (6 cells of 8.33 mm) plus a one-cell quiet zone on each side.
  EXPECT_NE(text.str().find("width=\"66.6667mm\""), std::string::npos) << text.str().substr(0, 300);
}

TEST_F(CliTest, PrintWritesAChArUcoBoardAtExactSize) {
  const fs::path svg = dir_ / "charuco.svg";
  const CliRun r = run("print --target charuco:5x7:40mm:20mm:aruco_6x6_250 -o " + svg.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("charuco board"), std::string::npos) << r.out;
  std::ifstream in(svg);
  std::stringstream text;
  text << in.rdbuf();
  // 5 squares of 40 mm plus half a square of margin on each side.
  EXPECT_NE(text.str().find("width=\"240mm\""), std::string::npos) << text.str().substr(0, 300);
  const CliRun too_big =
      run("print --target charuco:5x7:40mm:20mm:aruco_6x6_250 --page a4 -o " + svg.string());
  EXPECT_EQ(too_big.exit_code, 2);
  EXPECT_NE(too_big.err.find("charuco board needs 240 x 326 mm"), std::string::npos) << too_big.err;
}

TEST_F(CliTest, PrintWritesAGridBoardFromItsFileAtExactSize) {
  const fs::path svg = dir_ / "grid.svg";
  const CliRun r = run("print --target " +
                       (fs::path(WAYMARK_SOURCE_DIR) / "examples/boards/a4_grid.yaml").string() +
                       " -o " + svg.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("grid board"), std::string::npos) << r.out;
  std::ifstream in(svg);
  std::stringstream text;
  text << in.rdbuf();
  // 3 markers of 50 mm and 2 gaps of 20 mm, plus two cells (12.5 mm) of margin on each side.
  EXPECT_NE(text.str().find("width=\"215mm\""), std::string::npos) << text.str().substr(0, 300);
}

TEST_F(CliTest, PrintOfABorderSideWritesTheLargerPrintedSquareAndSaysBoth) {
  const fs::path svg = dir_ / "tag41.svg";
  const CliRun r = run("print --target marker:apriltag_41h12:0:border=50mm -o " + svg.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(svg);
  std::stringstream text;
  text << in.rdbuf();
  // 90 mm of marker (9 cells of 10 mm), a one-cell quiet zone on each side and the 6 mm label
  // band (the page is as wide as the label).
  EXPECT_NE(text.str().find("height=\"116mm\""), std::string::npos) << text.str().substr(0, 300);
  const std::string both = "90mm (AprilTag size 50mm)";
  EXPECT_NE(text.str().find(">apriltag_41h12 id 0, " + both + "</text>"), std::string::npos);
  EXPECT_NE(r.out.find("apriltag_41h12 marker size: " + both), std::string::npos) << r.out;

  const CliRun classic =
      run("print --target marker:apriltag_36h11:0:border=80mm -o " + (dir_ / "tag36.svg").string());
  ASSERT_EQ(classic.exit_code, 0) << classic.err;
  EXPECT_NE(classic.out.find("apriltag_36h11 marker size: 80mm\n"), std::string::npos)
      << classic.out;
}

TEST_F(CliTest, PrintRefusesABadSideForm) {
  const CliRun r =
      run("print --target marker:apriltag_41h12:0:width=50mm -o " + (dir_ / "x.svg").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("error: target 'marker:apriltag_41h12:0:width=50mm'"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("border=LENGTH"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "x.svg"));
}

TEST_F(CliTest, HelpOfPrintAndDetectStatesWhichSquareTheSizeIs) {
  for (const char* command : {"print --help", "detect --help"}) {
    const CliRun r = run(command);
    EXPECT_EQ(r.exit_code, 0) << command << ": " << r.err;
    EXPECT_NE(r.out.find("printed square"), std::string::npos) << command << ": " << r.out;
    EXPECT_NE(r.out.find("marker:apriltag_41h12:0:border=50mm"), std::string::npos)
        << command << ": " << r.out;
  }
  // print's help lists the families, as detect's --family help promises.
  const CliRun print = run("print --help");
  for (const char* family : {"aruco_4x4_50", "apriltag_custom48h12", "artag"}) {
    EXPECT_NE(print.out.find(family), std::string::npos) << family;
  }
}

TEST_F(CliTest, CalibrateWritesAFileAndAFailedRunKeepsIt) {
  const fs::path camera = dir_ / "camera.yml";
  std::string photos;
  for (const char* n :
       {"01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14"}) {
    // Appended piecewise: g++ 12 warns falsely (-Wrestrict) on " " + std::string.
    std::string name = "left";
    name += n;
    name += ".jpg";
    photos += ' ';
    photos += (kOpenCvData / name).string();
  }
  const CliRun r = run("calibrate --target checkerboard:9x6:25mm -o " + camera.string() + photos);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // stderr is a file here: progress comes as plain lines, never rewritten with '\r'.
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  EXPECT_EQ(r.err.rfind("detecting: 13 frames, 13 with the board\n", 0), 0u) << r.err;
  const auto summary = nlohmann::json::parse(r.out);
  // OpenCV's sample calibration of the same camera has fx = 535.9 px.
  EXPECT_NEAR(summary["camera"]["fx_px"].get<double>(), 535.9, 0.01 * 535.9);
  ASSERT_TRUE(fs::exists(camera));
  std::ifstream before_in(camera);
  std::stringstream before;
  before << before_in.rdbuf();

  // A truncated photo among them is left out and named; the calibration is written, exit 3.
  std::ifstream in(kOpenCvData / "left10.jpg", std::ios::binary);
  const std::string jpeg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path cut = dir_ / "left10_cut.jpg";
  std::ofstream(cut, std::ios::binary) << jpeg.substr(0, 2048);
  const fs::path partial_camera = dir_ / "partial.yml";
  const CliRun partial = run("calibrate --target checkerboard:9x6:25mm -o " +
                             partial_camera.string() + photos + " " + cut.string());
  EXPECT_EQ(partial.exit_code, 3) << partial.err;
  EXPECT_TRUE(fs::exists(partial_camera));
  EXPECT_NE(partial.err.find("could not read 1 frames:"), std::string::npos) << partial.err;
  const auto partial_summary = nlohmann::json::parse(partial.out);
  ASSERT_EQ(partial_summary["unreadable_frames"].size(), 1u);
  EXPECT_NE(partial_summary["unreadable_frames"][0].get<std::string>().find("left10_cut.jpg"),
            std::string::npos);
  EXPECT_EQ(partial_summary["frames_read"], 14);

  const CliRun failed = run("calibrate --target checkerboard:9x6:25mm -o " + camera.string() + " " +
                            (kOpenCvData / "baboon.jpg").string());
  EXPECT_NE(failed.exit_code, 0);
  EXPECT_NE(failed.err.find("no complete checkerboard"), std::string::npos) << failed.err;
  std::ifstream after_in(camera);
  std::stringstream after;
  after << after_in.rdbuf();
  EXPECT_EQ(after.str(), before.str());
}

// ChArUco views with the board partly out of view in many of them calibrate as checkerboard
// views do: the same report and files. A spec without units fails before anything is written.
TEST_F(CliTest, CalibrateFromPartlyVisibleCharucoBoards) {
  waymark::Distortion lens;
  lens.k1 = -0.25;
  lens.k2 = 0.08;
  const waymark::Camera truth(500.0, 501.5, 321.6, 178.95, 640, 360, lens);
  waymark::CharucoCalibrationViewSpec spec;
  spec.camera = truth;
  spec.board.squares_x = 9;
  spec.board.squares_y = 6;
  spec.board.square_m = 0.03;
  spec.board.marker_m = 0.0225;
  std::string images;
  int partial = 0;
  for (int k = 0; k < 14; ++k) {
    const waymark::CharucoCalibrationView view =
        waymark::random_charuco_calibration_view(spec, 7100 + k);
    partial += view.partial ? 1 : 0;
    const fs::path image = dir_ / ("view" + std::to_string(k) + ".png");
    ASSERT_TRUE(cv::imwrite(image.string(), view.rendered.gray));
    images += ' ';
    images += image.string();
  }
  ASSERT_GE(partial, 5);
  const fs::path camera = dir_ / "charuco.yml";
  const CliRun r = run("calibrate --target charuco:9x6:30mm:22.5mm:aruco_6x6_250 -o " +
                       camera.string() + images);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["views_found"], 14);
  EXPECT_NEAR(summary["camera"]["fx_px"].get<double>(), truth.fx_px(), 0.002 * truth.fx_px());
  EXPECT_NEAR(summary["camera"]["cx_px"].get<double>(), truth.cx_px(), 0.002 * truth.fx_px());
  EXPECT_GT(summary["std_dev"]["fx_px"].get<double>(), 0);
  ASSERT_EQ(summary["views"].size(), 14u);
  int partial_views = 0;
  for (const auto& view : summary["views"]) {
    EXPECT_GE(view["corners"].get<int>(), 6);
    partial_views += view["corners"].get<int>() < 40 ? 1 : 0;
  }
  EXPECT_GE(partial_views, 5) << "the report shows each view's corners, fewer for a cut board";
  for (const char* part : {"px RMS over all views", "coverage:", "advice:", "view13.png"}) {
    EXPECT_NE(r.err.find(part), std::string::npos) << part << " in " << r.err;
  }
  EXPECT_TRUE(fs::exists(camera));
  EXPECT_TRUE(fs::exists(dir_ / "charuco_coverage.png"));

  const CliRun check = run("check-calibration --camera " + camera.string() +
                           " --target charuco:9x6:30mm:22.5mm:aruco_6x6_250" + images);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  EXPECT_EQ(nlohmann::json::parse(check.out)["views_checked"], 14);

  const fs::path unwritten = dir_ / "unwritten.yml";
  const CliRun no_units =
      run("calibrate --target charuco:9x6:30:22.5:aruco_6x6_250 -o " + unwritten.string() + images);
  EXPECT_EQ(no_units.exit_code, 2) << no_units.err;
  EXPECT_NE(no_units.err.find("unit"), std::string::npos) << no_units.err;
  EXPECT_NE(no_units.err.find("charuco:9x6:30:22.5:aruco_6x6_250"), std::string::npos)
      << no_units.err;
  EXPECT_FALSE(fs::exists(unwritten));
  EXPECT_FALSE(fs::exists(dir_ / "unwritten_coverage.png"));
  const CliRun grid =
      run("calibrate --target grid:5x7:40mm:10mm:aruco_6x6_250 -o " + unwritten.string() + images);
  EXPECT_EQ(grid.exit_code, 2) << grid.err;
  EXPECT_NE(grid.err.find("grid board cannot be calibrated from"), std::string::npos) << grid.err;
}

TEST_F(CliTest, DemoTracksTheWholeSequenceWithinTheAccuracyPromise) {
  const CliRun r = run("demo --out " + (dir_ / "demo").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 90u);
  for (const auto& frame : lines) {
    ASSERT_TRUE(frame["detected"].get<bool>());
    EXPECT_TRUE(frame["boards"][0]["smoothed"].get<bool>());
  }
  EXPECT_TRUE(fs::exists(dir_ / "demo" / "demo_0089.png"));
  EXPECT_NE(r.err.find("90 of 90 frames detected"), std::string::npos) << r.err;
  // The distance shrinks from 3 m to 0.5 m along the sequence.
  EXPECT_NEAR(lines.front()["boards"][0]["distance_m"].get<double>(), 3.0, 0.1);
  EXPECT_NEAR(lines.back()["boards"][0]["distance_m"].get<double>(), 0.5, 0.05);
}

// The example sheet rendered twice from one viewpoint, marker 5 slid 20 mm in the second frame:
// the map of the other five, in marker 0's frame, as the sheet's layout gives it, and marker 5
// named as moved, in the text report and in the JSON one.
TEST_F(CliTest, MapBuildWritesTheMapAndNamesTheMovedMarker) {
  const fs::path source = WAYMARK_SOURCE_DIR;
  ASSERT_EQ(run("render " + (source / "examples/scenes/a4_map.yaml").string() + " -o " +
                (dir_ / "a4").string())
                .exit_code,
            0);
  const fs::path map_file = dir_ / "built.yml";
  const std::string args = "map build --camera " +
                           (source / "examples/scenes/markers_desk_camera.yml").string() +
                           " --family apriltag_36h11 --side 50mm --anchor 0 -o " +
                           map_file.string() + " " + (dir_ / "a4").string();
  const CliRun r = run(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("apriltag_36h11 id 5: left out: moved between photos"), std::string::npos)
      << r.out;
  EXPECT_NE(r.err.find("wrote " + map_file.string() + " (5 markers)"), std::string::npos) << r.err;
  const waymark::MarkerMap map = waymark::load_marker_map(map_file);
  ASSERT_EQ(map.markers().size(), 5u);
  EXPECT_EQ(map.markers()[0].id, 0);
  // examples/maps/a4_six_markers.yaml: centres 117.5 mm apart along x, 150 mm along y.
  const double expected_in_anchor_m[5][2] = {
      {0, 0}, {0.1175, 0}, {0.235, 0}, {0, -0.15}, {0.1175, -0.15}};
  for (int i = 0; i < 5; ++i) {
    const auto& t = map.markers()[i].map_from_marker.translation_m();
    EXPECT_EQ(map.markers()[i].id, i);
    EXPECT_NEAR(t.x(), expected_in_anchor_m[i][0], 2e-3) << "id " << i;
    EXPECT_NEAR(t.y(), expected_in_anchor_m[i][1], 2e-3) << "id " << i;
  }
  const CliRun json = run(args + " --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto report = nlohmann::json::parse(json.out);
  ASSERT_EQ(report["markers"].size(), 6u);
  EXPECT_EQ(report["markers"][5]["id"], 5);
  EXPECT_EQ(report["markers"][5]["status"], "moved");
  EXPECT_EQ(report["markers"][5]["disagreeing_views"].size(), 2u);
  EXPECT_EQ(report["views"].size(), 2u);
}

// examples/scenes/a4_map.yaml with some marker specs replaced, written to `scene_file`.
void write_edited_a4_scene(const fs::path& scene_file,
                           const std::vector<std::pair<std::string, std::string>>& replacements) {
  std::ifstream in(fs::path(WAYMARK_SOURCE_DIR) / "examples/scenes/a4_map.yaml");
  std::string scene((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& [from, to] : replacements) {
    ASSERT_NE(scene.find(from), std::string::npos) << from;
    scene.replace(scene.find(from), from.size(), to);
  }
  std::ofstream(scene_file) << scene;
}

// The same sheet with markers 3 and 4 printed as aruco_6x6_250 of 40 mm: --markers gives each
// family its own side, and the aruco markers land where the layout puts them (a side of 50 mm
// for them would place them a quarter farther from the camera, centimetres off).
TEST_F(CliTest, MapBuildTakesASidePerFamily) {
  const fs::path source = WAYMARK_SOURCE_DIR;
  const fs::path scene_file = dir_ / "two_families.yaml";
  write_edited_a4_scene(scene_file,
                        {{"marker:apriltag_36h11:3:50mm", "marker:aruco_6x6_250:3:40mm"},
                         {"marker:apriltag_36h11:4:50mm", "marker:aruco_6x6_250:4:40mm"}});
  ASSERT_EQ(run("render " + scene_file.string() + " -o " + (dir_ / "two").string()).exit_code, 0);
  const fs::path map_file = dir_ / "two.yml";
  const CliRun r =
      run("map build --camera " + (source / "examples/scenes/markers_desk_camera.yml").string() +
          " --markers marker:apriltag_36h11:50mm --markers marker:aruco_6x6_250:40mm "
          "--anchor apriltag_36h11:0 -o " +
          map_file.string() + " " + (dir_ / "two").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const waymark::MarkerMap map = waymark::load_marker_map(map_file);
  // Marker 5 (36h11) moved in the second frame and is left out.
  ASSERT_EQ(map.markers().size(), 5u);
  const struct {
    std::string family;
    int id;
    double side_m, x_m, y_m;
  } expected[] = {{"apriltag_36h11", 0, 0.05, 0, 0},
                  {"apriltag_36h11", 1, 0.05, 0.1175, 0},
                  {"apriltag_36h11", 2, 0.05, 0.235, 0},
                  {"aruco_6x6_250", 3, 0.04, 0, -0.15},
                  {"aruco_6x6_250", 4, 0.04, 0.1175, -0.15}};
  for (std::size_t i = 0; i < 5; ++i) {
    const auto& m = map.markers()[i];
    EXPECT_EQ(m.family->name(), expected[i].family) << i;
    EXPECT_EQ(m.id, expected[i].id) << i;
    EXPECT_DOUBLE_EQ(m.side_m, expected[i].side_m) << i;
    EXPECT_NEAR(m.map_from_marker.translation_m().x(), expected[i].x_m, 2e-3) << i;
    EXPECT_NEAR(m.map_from_marker.translation_m().y(), expected[i].y_m, 2e-3) << i;
    EXPECT_NEAR(m.map_from_marker.translation_m().z(), 0, 2e-3) << i;
  }
}

// The sheet with marker 4 printed as a second id 1: both photos show id 1 at two places, so it is
// named as printed twice and left out, not averaged into one marker; an anchor printed twice
// fails the build, naming it.
TEST_F(CliTest, MapBuildNamesTwoPrintsOfOneId) {
  const fs::path source = WAYMARK_SOURCE_DIR;
  const fs::path scene_file = dir_ / "twice.yaml";
  write_edited_a4_scene(scene_file,
                        {{"marker:apriltag_36h11:4:50mm", "marker:apriltag_36h11:1:50mm"}});
  ASSERT_EQ(run("render " + scene_file.string() + " -o " + (dir_ / "twice").string()).exit_code, 0);
  const fs::path map_file = dir_ / "twice.yml";
  const std::string args = "map build --camera " +
                           (source / "examples/scenes/markers_desk_camera.yml").string() +
                           " --family apriltag_36h11 --side 50mm -o " + map_file.string() + " " +
                           (dir_ / "twice").string();
  const CliRun r = run(args + " --anchor 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("apriltag_36h11 id 1: left out: two prints of its id (seen at two places "
                       "in one photo): in 2 of 2 views"),
            std::string::npos)
      << r.out;
  const waymark::MarkerMap map = waymark::load_marker_map(map_file);
  EXPECT_EQ(map.markers().size(), 3u);  // 0, 2 and 3; 5 moved in the second photo
  EXPECT_EQ(map.find(waymark::marker_family("apriltag_36h11"), 1), nullptr);
  const CliRun json = run(args + " --anchor 0 --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  bool named = false;
  const auto report = nlohmann::json::parse(json.out);
  for (const auto& m : report["markers"]) {
    if (m["id"] != 1) continue;
    named = true;
    EXPECT_EQ(m["status"], "two_prints");
    EXPECT_EQ(m["views_seen_twice"].size(), 2u);
  }
  EXPECT_TRUE(named) << json.out;
  fs::remove(map_file);
  const CliRun anchor = run(args + " --anchor 1");
  EXPECT_EQ(anchor.exit_code, 2);
  EXPECT_NE(anchor.err.find("the anchor, apriltag_36h11 id 1, is printed twice"), std::string::npos)
      << anchor.err;
  EXPECT_FALSE(fs::exists(map_file));
}

// A build that cannot be made: "error: " naming why, exit 2, and the -o file as it was (or
// none, when there was none).
TEST_F(CliTest, FailedMapBuildLeavesTheMapFileAsItWas) {
  const fs::path source = WAYMARK_SOURCE_DIR;
  ASSERT_EQ(run("render " + (source / "examples/scenes/a4_map.yaml").string() + " -o " +
                (dir_ / "a4").string())
                .exit_code,
            0);
  const std::string camera =
      " --camera " + (source / "examples/scenes/markers_desk_camera.yml").string();
  const std::string photos = " " + (dir_ / "a4").string();
  struct Case {
    std::string args;
    std::string message_part;
  };
  for (const Case& c : {
           Case{"--family apriltag_36h11 --side 50mm --anchor 9" + photos,
                "the anchor, apriltag_36h11 id 9, is in none of the 2 images"},
           Case{"--family apriltag_36h11 --side 50mm --anchor 0 " +
                    (dir_ / "a4" / "frame_0000.png").string(),
                "a map needs at least 2 images"},
           Case{"--family apriltag_99h9 --side 50mm --anchor 0" + photos,
                "unknown marker family 'apriltag_99h9'"},
           Case{"--side 50mm --anchor 0" + photos, "--side 50mm without --family"},
           Case{"--family apriltag_36h11 --anchor 0" + photos,
                "--family apriltag_36h11 without --side"},
           Case{"--anchor 0" + photos, "no markers to map"},
           Case{"--family apriltag_36h11 --side 50mm --markers marker:aruco_6x6_250:40mm "
                "--anchor 0" +
                    photos,
                "--family/--side and --markers together"},
           Case{"--markers marker:apriltag_36h11:50mm --markers marker:apriltag_36h11:60mm "
                "--anchor 0" +
                    photos,
                "apriltag_36h11 is given twice with two sides"},
           Case{"--markers marker:apriltag_36h11:50mm --markers marker:aruco_6x6_250:40mm "
                "--anchor 0" +
                    photos,
                "name the anchor's as --anchor FAMILY:ID"},
           Case{"--markers marker:apriltag_36h11:50mm --anchor aruco_6x6_250:0" + photos,
                "aruco_6x6_250 is not among the families mapped"},
           Case{"--markers marker:apriltag_36h11:0:50mm --anchor 0" + photos, "--markers"},
           Case{"--markers marker:apriltag_36h11:50mm --anchor zero" + photos,
                "--anchor zero: expected a marker id"},
       }) {
    for (const bool existing : {true, false}) {
      const fs::path map_file = dir_ / "map.yml";
      fs::remove(map_file);
      if (existing) std::ofstream(map_file) << "a map the user had\n";
      const CliRun r = run("map build" + camera + " -o " + map_file.string() + " " + c.args);
      EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
      EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << c.args << "\n" << r.err;
      EXPECT_NE(r.err.find(c.message_part), std::string::npos) << c.args << "\n" << r.err;
      EXPECT_TRUE(r.out.empty()) << r.out;
      if (existing) {
        std::ifstream in(map_file);
        std::stringstream kept;
        kept << in.rdbuf();
        EXPECT_EQ(kept.str(), "a map the user had\n") << c.args;
      } else {
        EXPECT_FALSE(fs::exists(map_file)) << c.args;
      }
    }
  }
}

}  // namespace
