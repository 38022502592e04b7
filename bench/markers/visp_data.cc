#include "visp_data.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <fstream>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <opencv2/imgcodecs.hpp>

#include <waymark/core/camera.h>
#include <waymark/core/error.h>
#include <waymark/core/rigid3.h>
#include <waymark/markers/family.h>
#include <waymark/markers/marker_geometry.h>

namespace waymark::bench {
namespace {

const std::string kDir = "/usr/share/visp-images-data/ViSP-images/AprilTag/";

struct VispFamily {
  const char* stem;    // ViSP's file name stem
  const char* family;  // waymark's name (family.h)
  // ViSP's tagSizeScales: the border square's side over ViSP's tag size, which is AprilTag's
  // total width (for classic tags with the white ring around the border).
  double border_fraction;
};

// testAprilTag.cpp's families and scales, in its order.
constexpr VispFamily kFamilies[] = {
    {"tag16_05", "apriltag_16h5", 6.0 / 8},         {"tag25_09", "apriltag_25h9", 7.0 / 9},
    {"tag36_11", "apriltag_36h11", 8.0 / 10},       {"tag21_07", "apriltag_circle21h7", 5.0 / 9},
    {"tag49_12", "apriltag_circle49h12", 5.0 / 11}, {"tag48_12", "apriltag_custom48h12", 6.0 / 10},
    {"tag41_12", "apriltag_41h12", 5.0 / 9},        {"tag52_13", "apriltag_52h13", 6.0 / 10},
};

// The tags of every render (testAprilTag.cpp): ids 0..4, ViSP's tag size 0.25 m, 0.125 m for
// ids 3 and 4.
constexpr int kRenderTags = 5;
double visp_tag_size_m(int id) { return id >= 3 ? 0.125 : 0.25; }

std::string missing_hint() { return "; install visp-images-data with scripts/setup.sh"; }

cv::Mat read_gray(const std::string& path) {
  cv::Mat gray = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (gray.empty()) throw IoError("cannot read ViSP's image " + path + missing_hint());
  return gray;
}

std::ifstream open_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError("cannot read ViSP's file " + path + missing_hint());
  return in;
}

double longest_side(const Quad& corners) {
  double longest = 0;
  for (int k = 0; k < 4; ++k)
    longest = std::max(longest, (corners[(k + 1) % 4] - corners[k]).norm());
  return longest;
}

// A marker whose border square libapriltag (as ViSP stores it) reported as `p`.
TruthMarker from_apriltag(const std::string& family, int id,
                          const std::array<Eigen::Vector2d, 4>& p) {
  TruthMarker m;
  m.family = family;
  m.id = id;
  m.corners_px = printed_square_from_border(family, border_from_apriltag_corners(p));
  m.side_px = longest_side(m.corners_px);
  return m;
}

// corners_<stem>.txt: per tag a line with its id, then four lines "x y", libapriltag's p[0..3]
// (testAprilTag.cpp reads them so and compares them with vpDetectorAprilTag's corners, which are
// libapriltag's p[] unchanged).
std::vector<TruthMarker> read_corner_file(const std::string& path, const std::string& family) {
  std::ifstream in = open_text(path);
  std::vector<TruthMarker> markers;
  int id = 0;
  while (in >> id) {
    std::array<Eigen::Vector2d, 4> p;
    for (Eigen::Vector2d& c : p) {
      if (!(in >> c.x() >> c.y()))
        throw IoError(path + ": expected four \"x y\" lines after id " + std::to_string(id));
    }
    markers.push_back(from_apriltag(family, id, p));
  }
  if (markers.size() != kRenderTags)
    throw IoError(path + ": expected " + std::to_string(kRenderTags) + " tags, read " +
                  std::to_string(markers.size()));
  return markers;
}

// cMo_<id>.txt: the 4x4 camera_from_tag matrix, row by row. ViSP's tag frame (vpDetectorAprilTag's
// default, getTagsPoints3D) is waymark's marker frame: origin at the centre, x right and y up as
// printed, z out of the face (p[0], the tag's bottom-left, lies at (-s/2, -s/2, 0)).
Rigid3 read_pose(const std::string& path) {
  std::ifstream in = open_text(path);
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      if (!(in >> m(r, c))) throw IoError(path + ": expected a 4x4 matrix");
    }
  }
  return Rigid3::from_matrix4(m);
}

// The printed squares of a render's tags from ViSP's poses, seen by `camera`.
std::vector<TruthMarker> projected_truth(const VispFamily& visp, const std::vector<Rigid3>& poses,
                                         const Camera& camera) {
  const MarkerFamily& family = marker_family(visp.family);
  std::vector<TruthMarker> markers;
  for (int id = 0; id < kRenderTags; ++id) {
    const double border_side_m = visp_tag_size_m(id) * visp.border_fraction;
    const double printed_side_m = border_side_m * family.grid_cells() / family.border_side_cells();
    TruthMarker m;
    m.family = visp.family;
    m.id = id;
    const std::array<Eigen::Vector3d, 4> corners = marker_corners_in_marker(printed_side_m);
    for (int k = 0; k < 4; ++k) {
      const std::optional<Eigen::Vector2d> px =
          camera.project(poses[static_cast<std::size_t>(id)] * corners[k]);
      if (!px)
        throw IoError("ViSP's pose cMo_" + std::to_string(id) + ".txt puts tag " +
                      std::to_string(id) + " behind the camera");
      m.corners_px[k] = *px;
    }
    m.side_px = longest_side(m.corners_px);
    markers.push_back(std::move(m));
  }
  return markers;
}

}  // namespace

std::vector<Frame> visp_render_frames(int width_px, int height_px) {
  const bool vga = width_px == 640 && height_px == 480;
  if (!vga && !(width_px == 1920 && height_px == 1080)) {
    throw InvalidArgument("ViSP's AprilTag renders are 640x480 and 1920x1080, not " +
                          std::to_string(width_px) + "x" + std::to_string(height_px));
  }
  const std::string size = std::to_string(width_px) + "x" + std::to_string(height_px);
  const std::string folder = kDir + "benchmark/" + size + "/";
  std::vector<Rigid3> poses;
  for (int id = 0; id < kRenderTags; ++id) {
    poses.push_back(read_pose(kDir + "benchmark/640x480/cMo_" + std::to_string(id) + ".txt"));
  }
  // ViSP's perfApriltagDetection.cpp intrinsics for the 1920x1080 renders (the same field of view
  // as testAprilTag.cpp's 700, 320, 240 at 640x480). ViSP's principal point is measured from the
  // image's top-left edge, as libapriltag's corners are (the 640x480 poses projected so agree
  // with the corner files to 0.2 px, where a half-pixel shift would show): waymark's pixel (0,0)
  // is the centre of the top-left pixel, so 0.5 less.
  const Camera camera(2100, 2100, 960 - 0.5, 540 - 0.5, 1920, 1080);
  std::vector<Frame> frames;
  for (const VispFamily& visp : kFamilies) {
    Frame frame;
    const std::string image = visp.stem + ("_" + size + ".png");
    frame.gray = read_gray(folder + image);
    if (frame.gray.cols != width_px || frame.gray.rows != height_px) {
      throw IoError(folder + image + " is not " + size);
    }
    frame.source = "ViSP " + size + "/" + image;
    frame.families = {visp.family};
    frame.markers = vga ? read_corner_file(folder + "corners_" + visp.stem + ".txt", visp.family)
                        : projected_truth(visp, poses, camera);
    frames.push_back(std::move(frame));
  }
  return frames;
}

std::vector<Frame> visp_photo_frames() {
  const std::string path = kDir + "ground_truth_detection.txt";
  std::ifstream in = open_text(path);
  Frame frame;
  frame.gray = read_gray(kDir + "AprilTag.pgm");
  frame.source = "ViSP AprilTag.pgm";
  frame.families = {"apriltag_36h11"};
  // Per tag its message "36h11_id:_<id>" (vpDetectorAprilTag's, spaces as '_'), then four lines
  // "v u" (row first: testAprilTag.cpp reads them into vpImagePoint::set_ij), libapriltag's
  // p[0..3].
  const std::string prefix = "36h11_id:_";
  std::string message;
  while (in >> message) {
    if (message.rfind(prefix, 0) != 0)
      throw IoError(path + ": expected \"" + prefix + "<id>\", read \"" + message + "\"");
    int id = -1;
    const char* digits = message.data() + prefix.size();
    const char* end = message.data() + message.size();
    if (std::from_chars(digits, end, id).ptr != end || id < 0) {
      throw IoError(path + ": no tag id in \"" + message + "\"");
    }
    std::array<Eigen::Vector2d, 4> p;
    for (Eigen::Vector2d& c : p) {
      if (!(in >> c.y() >> c.x()))
        throw IoError(path + ": expected four \"v u\" lines after " + message);
    }
    frame.markers.push_back(from_apriltag("apriltag_36h11", id, p));
  }
  if (frame.markers.empty()) throw IoError(path + ": no tags");
  return {std::move(frame)};
}

}  // namespace waymark::bench
