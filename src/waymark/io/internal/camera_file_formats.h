#pragma once
// The two camera file formats behind load_camera / save_camera_* (see camera_file.h for the
// keys). Each loader receives a file that exists and was recognised as its format.

#include <filesystem>
#include <string>

#include <waymark/core/camera.h>

namespace waymark::internal {

Camera load_camera_opencv(const std::filesystem::path& path);
Camera load_camera_ros(const std::filesystem::path& path);

// "'path': " — every camera file message starts with the file it is about.
inline std::string camera_file_prefix(const std::filesystem::path& path) {
  return "camera file '" + path.string() + "': ";
}

}  // namespace waymark::internal
