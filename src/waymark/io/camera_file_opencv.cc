// OpenCV FileStorage camera files, read and written with cv::FileStorage itself so that files
// from OpenCV's tools load unchanged and our files load in OpenCV's tools.

#include <exception>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

#include <opencv2/core.hpp>

#include <waymark/core/error.h>
#include <waymark/io/atomic_file.h>
#include <waymark/io/camera_file.h>
#include <waymark/io/internal/camera_file_formats.h>

namespace waymark {
namespace internal {
namespace {

// OpenCV 4.6's XML reader dereferences a null pointer when the file ends inside a tag (a file
// cut off after `<?xml version=`), a crash no exception handler can catch. Every XML file OpenCV
// writes ends with its closing tag, so a file without it is refused before OpenCV reads it.
bool is_cut_off_xml(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || text[first] != '<') return false;
  const std::size_t last = text.find_last_not_of(" \t\r\n");
  return !std::string_view(text).substr(0, last + 1).ends_with("</opencv_storage>");
}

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

// OpenCV allocates a matrix's rows x cols before it reads the data, so a typo in either would
// ask for gigabytes. No matrix of a camera file has a side over 14 (the longest distortion vector).
bool declares_small_matrix(const cv::FileNode& node) {
  constexpr int kMaxSide = 14;
  if (!node.isMap()) return false;
  const cv::FileNode rows = node["rows"];
  const cv::FileNode cols = node["cols"];
  return rows.isInt() && cols.isInt() && static_cast<int>(rows) >= 1 &&
         static_cast<int>(rows) <= kMaxSide && static_cast<int>(cols) >= 1 &&
         static_cast<int>(cols) <= kMaxSide;
}

cv::Mat read_matrix(const cv::FileStorage& storage, const std::filesystem::path& path,
                    const std::string& key, const std::string& expected) {
  const cv::FileNode node = required_node(storage, path, key, expected);
  cv::Mat matrix;
  if (declares_small_matrix(node)) {
    try {
      node >> matrix;
    } catch (const cv::Exception&) {
      matrix.release();
    }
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
  if (is_cut_off_xml(path)) {
    throw FormatError(camera_file_prefix(path) +
                      "is OpenCV XML without its closing </opencv_storage> tag; the file is cut "
                      "off or not written by OpenCV");
  }
  cv::FileStorage storage;
  try {
    storage.open(path.string(), cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    // OpenCV puts the parser's "file(line): what" into `func` and the parser's name into `err`.
    const std::string detail =
        e.code == cv::Error::StsParseError && !e.func.empty() ? e.func : e.err;
    throw FormatError(camera_file_prefix(path) +
                      "is not a valid OpenCV FileStorage file: " + detail);
  } catch (const std::exception&) {
    // OpenCV's YAML parser also fails outside its own errors, e.g. std::length_error on an
    // empty key after a nested one; what() then says nothing to a user.
    throw FormatError(camera_file_prefix(path) +
                      "is not a valid OpenCV FileStorage file (OpenCV's parser failed on it)");
  }
  if (!storage.isOpened()) {
    throw FormatError(camera_file_prefix(path) + "OpenCV FileStorage cannot parse it");
  }
  // Looking a key up in a top-level list makes OpenCV throw an assertion; an empty file (no
  // top-level node) gets the missing-key message below.
  if (!storage.root().isMap() && !storage.root().isNone()) {
    throw FormatError(camera_file_prefix(path) +
                      "its top level is not a map of keys (image_width, image_height, "
                      "camera_matrix, distortion_coefficients)");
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
