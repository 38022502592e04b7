#include <waymark/io/camera_file.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <string>

#include <waymark/core/error.h>
#include <waymark/io/internal/camera_file_formats.h>

namespace waymark {
namespace {

// The start decides: OpenCV FileStorage always starts YAML with its `%YAML:1.0` directive (and
// cannot read YAML without it), XML with `<`, JSON with `{`.
bool looks_like_opencv_file_storage(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw IoError(internal::camera_file_prefix(path) +
                  "cannot be opened for reading; check the path and its permissions");
  }
  char c = 0;
  while (in.get(c) && std::isspace(static_cast<unsigned char>(c))) {
  }
  if (!in) return false;  // empty or blank: let the ROS reader report the missing keys
  if (c == '<' || c == '{') return true;
  if (c != '%') return false;
  // "%YAML:1.0" is OpenCV's; a standard "%YAML 1.2" directive is plain YAML for yaml-cpp.
  char rest[5] = {};
  in.read(rest, 5);
  return std::string(rest, static_cast<std::size_t>(in.gcount())) == "YAML:";
}

// Camera files are text; a photo or any other binary given by mistake would otherwise reach the
// YAML parser, whose message quotes the offending raw byte. A NUL or a control character other
// than tab, line feed and carriage return in the first 4 KiB says binary.
bool looks_binary(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char head[4096];
  in.read(head, sizeof head);
  for (std::streamsize i = 0; i < in.gcount(); ++i) {
    const auto byte = static_cast<unsigned char>(head[i]);
    if (byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r') return true;
    if (byte == 0x7f) return true;
  }
  return false;
}

}  // namespace

Camera load_camera(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) {
    throw IoError(internal::camera_file_prefix(path) + "does not exist; check the path");
  }
  if (std::filesystem::is_directory(path, error)) {
    throw IoError(internal::camera_file_prefix(path) + "is a folder, not a camera file");
  }
  if (looks_binary(path)) {
    throw FormatError(
        internal::camera_file_prefix(path) +
        "is not a text file (an image?); a camera file is OpenCV YAML/XML/JSON or ROS "
        "camera_info YAML");
  }
  return looks_like_opencv_file_storage(path) ? internal::load_camera_opencv(path)
                                              : internal::load_camera_ros(path);
}

void CameraFileExtras::validate() const {
  if (avg_reprojection_error_px &&
      !(std::isfinite(*avg_reprojection_error_px) && *avg_reprojection_error_px >= 0)) {
    throw InvalidArgument("avg_reprojection_error_px must be a finite number >= 0, got " +
                          std::to_string(*avg_reprojection_error_px));
  }
  for (std::size_t i = 0; i < per_view_reprojection_errors_px.size(); ++i) {
    const double e = per_view_reprojection_errors_px[i];
    if (!(std::isfinite(e) && e >= 0)) {
      throw InvalidArgument("per_view_reprojection_errors_px[" + std::to_string(i) +
                            "] must be a finite number >= 0, got " + std::to_string(e));
    }
  }
}

}  // namespace waymark
