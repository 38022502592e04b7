#include "visp_apriltag.h"

#include <charconv>

#include <Eigen/Core>
#include <opencv2/imgcodecs.hpp>

#include <waymark/core/error.h>
#include <waymark/markers/family.h>
#include <waymark/markers/marker_geometry.h>

namespace waymark::bench {
namespace {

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

// ViSP's principal points are measured from the image's top-left edge, as libapriltag's corners
// are (vpDetectorAprilTag hands them to its pose unchanged; the 640x480 poses projected so agree
// with ViSP's corner files to 0.2 px, where a half-pixel shift would show). Waymark's pixel (0,0)
// is the centre of the top-left pixel, so the same camera has its principal point 0.5 px less.
Camera visp_camera(double f_x, double f_y, double c_x, double c_y, int width_px, int height_px) {
  return Camera(f_x, f_y, c_x - 0.5, c_y - 0.5, width_px, height_px);
}

std::string missing_hint() { return "; install visp-images-data with scripts/setup.sh"; }

// cMo_<id>.txt: the 4x4 camera_from_tag matrix, row by row. ViSP's tag frame (vpDetectorAprilTag's
// default, getTagsPoints3D; testAprilTag.cpp turns the truth by pi about x only for
// setZAlignedWithCameraAxis) is waymark's marker frame: origin at the centre, x right and y up as
// printed, z out of the face (p[0], the tag's bottom-left, lies at (-s/2, -s/2, 0)), so it is used
// unchanged.
Rigid3 read_pose_matrix(const std::string& path) {
  std::ifstream in = open_visp_text(path);
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      if (!(in >> m(r, c))) throw IoError(path + ": expected a 4x4 matrix");
    }
  }
  return Rigid3::from_matrix4(m);
}

// ground_truth_pose.txt: per tag its message "36h11_id:_<id>" then tx ty tz (metres) and
// thetaux thetauy thetauz (ViSP's theta-u, OpenCV's rvec), in the same tag frame as cMo.
std::vector<VispTag> read_photo_poses(const std::string& path, double printed_side_m) {
  std::ifstream in = open_visp_text(path);
  std::vector<VispTag> tags;
  std::string message;
  while (in >> message) {
    const int id = visp_photo_tag_id(path, message);
    Eigen::Vector3d t_m, theta_u;
    if (!(in >> t_m.x() >> t_m.y() >> t_m.z() >> theta_u.x() >> theta_u.y() >> theta_u.z()))
      throw IoError(path + ": expected six numbers after " + message);
    tags.push_back({id, printed_side_m, Rigid3::from_rvec_tvec(theta_u, t_m)});
  }
  if (tags.empty()) throw IoError(path + ": no tags");
  return tags;
}

}  // namespace

const std::string& visp_apriltag_dir() {
  static const std::string dir = "/usr/share/visp-images-data/ViSP-images/AprilTag/";
  return dir;
}

cv::Mat read_visp_gray(const std::string& path) {
  cv::Mat gray = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (gray.empty()) throw IoError("cannot read ViSP's image " + path + missing_hint());
  return gray;
}

std::ifstream open_visp_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError("cannot read ViSP's file " + path + missing_hint());
  return in;
}

int visp_photo_tag_id(const std::string& path, const std::string& message) {
  const std::string prefix = "36h11_id:_";
  int id = -1;
  const char* digits = message.data() + prefix.size();
  const char* end = message.data() + message.size();
  if (message.rfind(prefix, 0) != 0 || std::from_chars(digits, end, id).ptr != end || id < 0)
    throw IoError(path + ": expected \"" + prefix + "<id>\", read \"" + message + "\"");
  return id;
}

std::vector<VispImage> visp_renders(int width_px, int height_px) {
  const bool vga = width_px == 640 && height_px == 480;
  if (!vga && !(width_px == 1920 && height_px == 1080)) {
    throw InvalidArgument("ViSP's AprilTag renders are 640x480 and 1920x1080, not " +
                          std::to_string(width_px) + "x" + std::to_string(height_px));
  }
  const std::string size = std::to_string(width_px) + "x" + std::to_string(height_px);
  const std::string folder = visp_apriltag_dir() + "benchmark/" + size + "/";
  std::vector<Rigid3> poses;
  for (int id = 0; id < kRenderTags; ++id) {
    poses.push_back(read_pose_matrix(visp_apriltag_dir() + "benchmark/640x480/cMo_" +
                                     std::to_string(id) + ".txt"));
  }
  // testAprilTag.cpp's 700, 320, 240 at 640x480; perfApriltagDetection.cpp's 2100, 960, 540 at
  // 1920x1080 (the same field of view).
  const Camera camera = vga ? visp_camera(700, 700, 320, 240, width_px, height_px)
                            : visp_camera(2100, 2100, 960, 540, width_px, height_px);
  std::vector<VispImage> images;
  for (const VispFamily& visp : kFamilies) {
    VispImage image;
    image.stem = visp.stem;
    image.family = visp.family;
    const std::string file = visp.stem + ("_" + size + ".png");
    image.gray = read_visp_gray(folder + file);
    if (image.gray.cols != width_px || image.gray.rows != height_px)
      throw IoError(folder + file + " is not " + size);
    image.source = "ViSP " + size + "/" + file;
    image.camera = camera;
    const MarkerFamily& family = marker_family(visp.family);
    for (int id = 0; id < kRenderTags; ++id) {
      const double border_m = visp_tag_size_m(id) * visp.border_fraction;
      image.tags.push_back(
          {id, printed_side_m(family, border_m), poses[static_cast<std::size_t>(id)]});
    }
    images.push_back(std::move(image));
  }
  return images;
}

VispImage visp_photo() {
  VispImage image;
  image.stem = "tag36_11";
  image.family = "apriltag_36h11";
  image.source = "ViSP AprilTag.pgm";
  image.gray = read_visp_gray(visp_apriltag_dir() + "AprilTag.pgm");
  // testAprilTag.cpp's regression test: its camera and its tag size, 0.053 m, the border square
  // (for tag36h11 also the printed square).
  image.camera = visp_camera(615.1674805, 615.1675415, 312.1889954, 243.4373779, image.gray.cols,
                             image.gray.rows);
  const double side_m = printed_side_m(marker_family(image.family), 0.053);
  image.tags = read_photo_poses(visp_apriltag_dir() + "ground_truth_pose.txt", side_m);
  return image;
}

}  // namespace waymark::bench
