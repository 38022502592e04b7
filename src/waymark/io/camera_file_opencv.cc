// OpenCV FileStorage camera files, read and written with cv::FileStorage itself so that files
// from OpenCV's tools load unchanged and our files load in OpenCV's tools.

#include <string>

#include <opencv2/core.hpp>

#include <waymark/core/error.h>
#include <waymark/io/atomic_file.h>
#include <waymark/io/camera_file.h>
#include <waymark/io/internal/camera_file_formats.h>

namespace waymark {
namespace internal {
namespace {

cv::FileNode required_node(const cv::FileStorage& storage, const std::filesystem::path& path,
                           const std::string& key, const std::string& expected) {
  cv::FileNode node = storage[key];
  if (node.empty() || node.isNone()) {
    throw FormatError(camera_file_prefix(path) + "missing key '" + key + "' (expected " + expected +
                      ")");
  }
  return node;
}

int read_size(const cv::FileStorage& storage, const std::filesystem::path& path,
              const std::string& key) {
  const cv::FileNode node = required_node(storage, path, key, "a positive integer, pixels");
  if (!node.isInt() || static_cast<int>(node) <= 0) {
    throw FormatError(camera_file_prefix(path) + "key '" + key +
                      "' must be a positive integer (pixels)");
  }
  return static_cast<int>(node);
}

cv::Mat read_matrix(const cv::FileStorage& storage, const std::filesystem::path& path,
                    const std::string& key, const std::string& expected) {
  const cv::FileNode node = required_node(storage, path, key, expected);
  cv::Mat matrix;
  try {
    node >> matrix;
  } catch (const cv::Exception&) {
    matrix.release();
  }
  if (matrix.empty() || matrix.channels() != 1) {
    throw FormatError(camera_file_prefix(path) + "key '" + key +
                      "' must be an !!opencv-matrix: " + expected);
  }
  return matrix;
}

bool is_vector_of(const cv::Mat& m, int n) {
  return (m.rows == 1 && m.cols == n) || (m.cols == 1 && m.rows == n);
}

std::string shape(const cv::Mat& m) {
  return std::to_string(m.rows) + "x" + std::to_string(m.cols);
}

int file_storage_format_for(const std::filesystem::path& path) {
  const std::string extension = path.extension().string();
  if (extension == ".xml") return cv::FileStorage::FORMAT_XML;
  if (extension == ".json") return cv::FileStorage::FORMAT_JSON;
  return cv::FileStorage::FORMAT_YAML;
}

}  // namespace

Camera load_camera_opencv(const std::filesystem::path& path) {
  cv::FileStorage storage;
  try {
    storage.open(path.string(), cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    // OpenCV puts the parser's "file(line): what" into `func` and the parser's name into `err`.
    const std::string detail =
        e.code == cv::Error::StsParseError && !e.func.empty() ? e.func : e.err;
    throw FormatError(camera_file_prefix(path) +
                      "is not a valid OpenCV FileStorage file: " + detail);
  }
  if (!storage.isOpened()) {
    throw FormatError(camera_file_prefix(path) + "OpenCV FileStorage cannot parse it");
  }
  const int width = read_size(storage, path, "image_width");
  const int height = read_size(storage, path, "image_height");
  const cv::Mat k = read_matrix(storage, path, "camera_matrix", "3x3 [fx 0 cx; 0 fy cy; 0 0 1]");
  if (k.rows != 3 || k.cols != 3) {
    throw FormatError(camera_file_prefix(path) + "key 'camera_matrix' must be 3x3, got " +
                      shape(k));
  }
  const cv::Mat d = read_matrix(storage, path, "distortion_coefficients",
                                "1xN or Nx1 with N = 4, 5, 8, 12 or 14");
  if (!(is_vector_of(d, 4) || is_vector_of(d, 5) || is_vector_of(d, 8) || is_vector_of(d, 12) ||
        is_vector_of(d, 14))) {
    throw FormatError(camera_file_prefix(path) +
                      "key 'distortion_coefficients' must be 1xN or Nx1 with N = 4, 5, 8, 12 "
                      "or 14, got " +
                      shape(d));
  }
  try {
    return Camera::from_opencv(k, d, width, height);
  } catch (const InvalidArgument& e) {
    throw FormatError(camera_file_prefix(path) + e.what());
  }
}

}  // namespace internal

void save_camera_opencv(const std::filesystem::path& path, const Camera& camera,
                        const CameraFileExtras& extras) {
  extras.validate();
  write_file_atomically(path, [&](const std::filesystem::path& temporary) {
    cv::FileStorage storage;
    try {
      storage.open(temporary.string(),
                   cv::FileStorage::WRITE | internal::file_storage_format_for(path));
    } catch (const cv::Exception& e) {
      throw IoError(internal::camera_file_prefix(path) + "cannot be written: " + e.err);
    }
    if (!storage.isOpened()) {
      throw IoError(internal::camera_file_prefix(path) + "cannot be written");
    }
    storage << "image_width" << camera.width_px();
    storage << "image_height" << camera.height_px();
    storage << "camera_matrix" << camera.camera_matrix();
    // A column, as cv::calibrateCamera returns it and OpenCV's sample writes it.
    storage << "distortion_coefficients" << cv::Mat(camera.distortion_coefficients().t());
    if (extras.avg_reprojection_error_px) {
      storage << "avg_reprojection_error" << *extras.avg_reprojection_error_px;
    }
    if (!extras.per_view_reprojection_errors_px.empty()) {
      storage << "per_view_reprojection_errors" << cv::Mat(extras.per_view_reprojection_errors_px);
    }
    storage.release();
  });
}

}  // namespace waymark
