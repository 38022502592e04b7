// ROS camera_info YAML (the format of camera_calibration_parsers), read and written with
// yaml-cpp so that errors carry line numbers.

#include <array>
#include <charconv>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include <waymark/core/error.h>
#include <waymark/io/atomic_file.h>
#include <waymark/io/camera_file.h>
#include <waymark/io/internal/camera_file_formats.h>

namespace waymark {
namespace internal {
namespace {

struct RosMatrix {
  int rows = 0;
  int cols = 0;
  std::vector<double> data;
};

class RosReader {
 public:
  explicit RosReader(const std::filesystem::path& path) : path_(path) {
    try {
      root_ = YAML::LoadFile(path.string());
    } catch (const YAML::BadFile&) {
      throw IoError(camera_file_prefix(path) + "cannot be opened for reading");
    } catch (const YAML::Exception& e) {
      throw FormatError(camera_file_prefix(path) + "line " + std::to_string(e.mark.line + 1) +
                        ": not valid YAML: " + e.msg);
    }
    if (!root_.IsMap()) {
      throw FormatError(camera_file_prefix(path) +
                        "expected a ROS camera_info YAML mapping (image_width, image_height, "
                        "camera_matrix, distortion_model, distortion_coefficients, ...) or an "
                        "OpenCV FileStorage file starting with %YAML:1.0");
    }
  }

  YAML::Node required(const std::string& key, const std::string& expected) const {
    YAML::Node node = root_[key];
    if (!node) {
      throw FormatError(camera_file_prefix(path_) + "missing key '" + key + "' (expected " +
                        expected + ")");
    }
    return node;
  }

  int size(const std::string& key) const {
    const YAML::Node node = required(key, "a positive integer, pixels");
    const int value = scalar<int>(node, key, "a positive integer (pixels)");
    if (value <= 0) fail(node, key, "a positive integer (pixels), got " + std::to_string(value));
    return value;
  }

  std::string string(const std::string& key, const std::string& expected) const {
    const YAML::Node node = required(key, expected);
    return scalar<std::string>(node, key, expected);
  }

  // A {rows, cols, data} matrix. `rows`/`cols` of 0 accept any count; the product must match
  // the number of data entries.
  std::optional<RosMatrix> matrix(const std::string& key, int rows, int cols,
                                  bool required_key) const {
    const std::string expected = "{rows: " + (rows ? std::to_string(rows) : "R") +
                                 ", cols: " + (cols ? std::to_string(cols) : "C") +
                                 ", data: [...]}";
    if (!required_key && !root_[key]) return std::nullopt;
    const YAML::Node node = required(key, expected);
    if (!node.IsMap()) fail(node, key, expected);
    if (node.Tag().find("opencv-matrix") != std::string::npos) {
      fail(node, key,
           "a ROS matrix; this looks like an OpenCV FileStorage file, which must start with "
           "the line %YAML:1.0");
    }
    RosMatrix m;
    m.rows = scalar<int>(sub(node, key, "rows", expected), key + ".rows", "an integer");
    m.cols = scalar<int>(sub(node, key, "cols", expected), key + ".cols", "an integer");
    const YAML::Node data = sub(node, key, "data", expected);
    if (!data.IsSequence()) fail(data, key + ".data", "a list of numbers");
    for (std::size_t i = 0; i < data.size(); ++i) {
      m.data.push_back(scalar<double>(data[i], key + ".data", "a list of numbers"));
    }
    if ((rows && m.rows != rows) || (cols && m.cols != cols) || m.rows <= 0 || m.cols <= 0) {
      fail(node, key,
           expected + ", got rows " + std::to_string(m.rows) + ", cols " + std::to_string(m.cols));
    }
    if (static_cast<std::size_t>(m.rows) * static_cast<std::size_t>(m.cols) != m.data.size()) {
      fail(data, key + ".data",
           std::to_string(m.rows * m.cols) + " numbers (rows x cols), got " +
               std::to_string(m.data.size()));
    }
    return m;
  }

 private:
  YAML::Node sub(const YAML::Node& node, const std::string& key, const std::string& field,
                 const std::string& expected) const {
    YAML::Node child = node[field];
    if (!child) fail(node, key, expected + " (no '" + field + "')");
    return child;
  }

  template <typename T>
  T scalar(const YAML::Node& node, const std::string& key, const std::string& expected) const {
    if (!node.IsScalar()) fail(node, key, expected);
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(node, key, expected + ", got '" + node.Scalar() + "'");
    }
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& expected) const {
    throw FormatError(camera_file_prefix(path_) + "line " + std::to_string(node.Mark().line + 1) +
                      ": key '" + key + "' must be " + expected);
  }

  std::filesystem::path path_;
  YAML::Node root_;
};

Distortion distortion_from(const std::string& model, const RosMatrix& d,
                           const std::filesystem::path& path) {
  const std::size_t expected = model == "plumb_bob" ? 5 : 8;
  if (d.data.size() != expected || (d.rows != 1 && d.cols != 1)) {
    throw FormatError(camera_file_prefix(path) + "key 'distortion_coefficients' must hold " +
                      std::to_string(expected) + " numbers (rows: 1) for distortion_model " +
                      model + ", got " + std::to_string(d.data.size()));
  }
  Distortion out;
  double* slots[8] = {&out.k1, &out.k2, &out.p1, &out.p2, &out.k3, &out.k4, &out.k5, &out.k6};
  for (std::size_t i = 0; i < expected; ++i) *slots[i] = d.data[i];
  return out;
}

void emit_matrix(YAML::Emitter& out, const std::string& key, int rows, int cols,
                 const std::vector<double>& data) {
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "rows" << YAML::Value << rows;
  out << YAML::Key << "cols" << YAML::Value << cols;
  // Shortest text that reads back exactly ("0.1", not yaml-cpp's "0.10000000000000001").
  out << YAML::Key << "data" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const double value : data) {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, value);
    out << std::string(text, result.ptr);
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
}

}  // namespace

Camera load_camera_ros(const std::filesystem::path& path) {
  const RosReader reader(path);
  const int width = reader.size("image_width");
  const int height = reader.size("image_height");
  const RosMatrix k = *reader.matrix("camera_matrix", 3, 3, true);
  const std::string model = reader.string("distortion_model", "plumb_bob or rational_polynomial");
  if (model != "plumb_bob" && model != "rational_polynomial") {
    throw FormatError(camera_file_prefix(path) + "distortion_model '" + model +
                      "' is not supported; expected plumb_bob or rational_polynomial (fisheye "
                      "'equidistant' is not supported yet)");
  }
  const RosMatrix d = *reader.matrix("distortion_coefficients", 0, 0, true);
  reader.matrix("rectification_matrix", 3, 3, false);
  reader.matrix("projection_matrix", 3, 4, false);
  const Distortion distortion = distortion_from(model, d, path);
  const auto& kd = k.data;
  if (kd[1] != 0 || kd[3] != 0 || kd[6] != 0 || kd[7] != 0 || kd[8] != 1) {
    throw FormatError(camera_file_prefix(path) +
                      "key 'camera_matrix' must be [fx 0 cx; 0 fy cy; 0 0 1] (no skew)");
  }
  try {
    return Camera(kd[0], kd[4], kd[2], kd[5], width, height, distortion);
  } catch (const InvalidArgument& e) {
    throw FormatError(camera_file_prefix(path) + e.what());
  }
}

}  // namespace internal

void save_camera_ros(const std::filesystem::path& path, const Camera& camera,
                     const std::string& camera_name) {
  const Distortion& d = camera.distortion();
  const bool rational = d.k4 != 0 || d.k5 != 0 || d.k6 != 0;
  std::vector<double> coefficients = {d.k1, d.k2, d.p1, d.p2, d.k3};
  if (rational) coefficients.insert(coefficients.end(), {d.k4, d.k5, d.k6});
  const double fx = camera.fx_px(), fy = camera.fy_px(), cx = camera.cx_px(), cy = camera.cy_px();

  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "image_width" << YAML::Value << camera.width_px();
  out << YAML::Key << "image_height" << YAML::Value << camera.height_px();
  out << YAML::Key << "camera_name" << YAML::Value << camera_name;
  internal::emit_matrix(out, "camera_matrix", 3, 3, {fx, 0, cx, 0, fy, cy, 0, 0, 1});
  out << YAML::Key << "distortion_model" << YAML::Value
      << (rational ? "rational_polynomial" : "plumb_bob");
  internal::emit_matrix(out, "distortion_coefficients", 1, static_cast<int>(coefficients.size()),
                        coefficients);
  internal::emit_matrix(out, "rectification_matrix", 3, 3, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  internal::emit_matrix(out, "projection_matrix", 3, 4, {fx, 0, cx, 0, 0, fy, cy, 0, 0, 0, 1, 0});
  out << YAML::EndMap;
  write_file_atomically(path, std::string(out.c_str()) + "\n");
}

}  // namespace waymark
