#pragma once
// Strict reading of hand-written YAML: every map is checked for unknown keys, every required
// field must be there, every value must have the expected type, and each failure is a
// FormatError of the form "FILE:LINE: FIELD: what is wrong; what to do". Every YAML file
// waymark defines is read with it: scene files (sim/scene_file.h), board files
// (sim/board_file.h) and marker maps (maps/marker_map_file.h).

#include <initializer_list>
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

namespace waymark {

class YamlFields {
 public:
  explicit YamlFields(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  // Throws FormatError "FILE:LINE: FIELD: message", LINE from the node's mark (1-based).
  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& message) const;

  // Checks that `node` (named `field`) is a map whose keys are all in `allowed`.
  void expect_map(const YAML::Node& node, const std::string& field,
                  std::initializer_list<std::string_view> allowed) const;
  // The value under `key` of map `node`; throws naming `field`.key when it is absent.
  YAML::Node require(const YAML::Node& node, const std::string& field,
                     const std::string& key) const;

  double number(const YAML::Node& node, const std::string& field) const;
  int integer(const YAML::Node& node, const std::string& field) const;
  std::string text(const YAML::Node& node, const std::string& field) const;
  // A list of exactly N numbers.
  Eigen::Vector2d vector2(const YAML::Node& node, const std::string& field) const;
  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& field) const;

 private:
  std::string file_;
};

}  // namespace waymark
