#include "visp_data.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <optional>
#include <string>

#include <Eigen/Core>

#include <waymark/core/error.h>
#include <waymark/markers/marker_geometry.h>

#include "visp_apriltag.h"

namespace waymark::bench {
namespace {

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
std::vector<TruthMarker> read_corner_file(const std::string& path, const std::string& family,
                                          std::size_t tags) {
  std::ifstream in = open_visp_text(path);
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
  if (markers.size() != tags)
    throw IoError(path + ": expected " + std::to_string(tags) + " tags, read " +
                  std::to_string(markers.size()));
  return markers;
}

// The printed squares of a render's tags from their true poses, seen by the render's camera.
std::vector<TruthMarker> projected_truth(const VispImage& image) {
  std::vector<TruthMarker> markers;
  for (const VispTag& tag : image.tags) {
    TruthMarker m;
    m.family = image.family;
    m.id = tag.id;
    const std::array<Eigen::Vector3d, 4> corners = marker_corners_in_marker(tag.printed_side_m);
    for (int k = 0; k < 4; ++k) {
      const std::optional<Eigen::Vector2d> px =
          image.camera.project(tag.camera_from_marker * corners[k]);
      if (!px)
        throw IoError("ViSP's pose cMo_" + std::to_string(tag.id) + ".txt puts tag " +
                      std::to_string(tag.id) + " behind the camera");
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
  std::vector<Frame> frames;
  for (VispImage& image : visp_renders(width_px, height_px)) {
    Frame frame;
    frame.gray = std::move(image.gray);
    frame.source = image.source;
    frame.families = {image.family};
    frame.markers = vga ? read_corner_file(visp_apriltag_dir() + "benchmark/640x480/corners_" +
                                               image.stem + ".txt",
                                           image.family, image.tags.size())
                        : projected_truth(image);
    frames.push_back(std::move(frame));
  }
  return frames;
}

std::vector<Frame> visp_photo_frames() {
  const std::string path = visp_apriltag_dir() + "ground_truth_detection.txt";
  std::ifstream in = open_visp_text(path);
  Frame frame;
  frame.gray = read_visp_gray(visp_apriltag_dir() + "AprilTag.pgm");
  frame.source = "ViSP AprilTag.pgm";
  frame.families = {"apriltag_36h11"};
  // Per tag its message "36h11_id:_<id>" (vpDetectorAprilTag's, spaces as '_'), then four lines
  // "v u" (row first: testAprilTag.cpp reads them into vpImagePoint::set_ij), libapriltag's
  // p[0..3].
  std::string message;
  while (in >> message) {
    const int id = visp_photo_tag_id(path, message);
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
