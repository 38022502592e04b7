// Camera files (io/camera_file.h): the input is the file's content, OpenCV FileStorage (YAML,
// XML, JSON) or ROS camera_info YAML, written to a scratch file since load_camera reads a path.
// Loading must give a camera or throw waymark::Error. A camera that loads must come back
// unchanged through both writers, since `waymark calibrate` writes what the other commands read.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>

#include <waymark/core/camera.h>
#include <waymark/core/error.h>
#include <waymark/io/camera_file.h>

#include "fuzz_check.h"
#include "scratch_folder.h"

namespace {

bool same_camera(const waymark::Camera& a, const waymark::Camera& b) {
  return a.fx_px() == b.fx_px() && a.fy_px() == b.fy_px() && a.cx_px() == b.cx_px() &&
         a.cy_px() == b.cy_px() && a.width_px() == b.width_px() && a.height_px() == b.height_px() &&
         a.distortion().opencv_order() == b.distortion().opencv_order();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const waymark::fuzz::ScratchFolder folder("camera_file");
  waymark::Camera camera(1, 1, 0, 0, 1, 1);
  try {
    camera = waymark::load_camera(folder.write("camera.yaml", std::span(data, size)));
  } catch (const waymark::Error&) {
    return 0;
  }
  const std::filesystem::path opencv_copy = folder / "opencv.yaml";
  waymark::save_camera_opencv(opencv_copy, camera);
  waymark::fuzz::check(same_camera(waymark::load_camera(opencv_copy), camera),
                       "a loaded camera reads back unchanged from save_camera_opencv");
  const std::filesystem::path ros_copy = folder / "ros.yaml";
  waymark::save_camera_ros(ros_copy, camera, "fuzz");
  waymark::fuzz::check(same_camera(waymark::load_camera(ros_copy), camera),
                       "a loaded camera reads back unchanged from save_camera_ros");
  return 0;
}
