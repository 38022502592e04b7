#include <waymark/io/yaml_fields.h>

#include <cmath>

#include <waymark/core/error.h>

namespace waymark {
namespace {

std::string join(std::initializer_list<std::string_view> names) {
  std::string out;
  for (std::string_view name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

}  // namespace

void YamlFields::fail(const YAML::Node& node, const std::string& field,
                      const std::string& message) const {
  const YAML::Mark mark = node.Mark();
  const std::string line = mark.is_null() ? "" : ":" + std::to_string(mark.line + 1);
  throw FormatError(file_ + line + ": " + (field.empty() ? "" : field + ": ") + message);
}

void YamlFields::expect_map(const YAML::Node& node, const std::string& field,
                            std::initializer_list<std::string_view> allowed) const {
  if (!node.IsMap()) fail(node, field, "expected a map with fields " + join(allowed));
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    bool known = false;
    for (std::string_view name : allowed) known = known || name == key;
    if (!known) {
      fail(entry.first, field.empty() ? key : field + "." + key,
           "unknown field; expected one of " + join(allowed) + " (check the spelling)");
    }
  }
}

YAML::Node YamlFields::require(const YAML::Node& node, const std::string& field,
                               const std::string& key) const {
  const YAML::Node value = node[key];
  if (!value) {
    fail(node, field.empty() ? key : field + "." + key, "missing; this field is required");
  }
  return value;
}

double YamlFields::number(const YAML::Node& node, const std::string& field) const {
  double value = 0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    fail(node, field, "expected a finite number");
  }
  return value;
}

int YamlFields::integer(const YAML::Node& node, const std::string& field) const {
  int value = 0;
  if (!node.IsScalar() || !YAML::convert<int>::decode(node, value)) {
    fail(node, field, "expected a whole number");
  }
  return value;
}

std::string YamlFields::text(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) fail(node, field, "expected a text value");
  return node.Scalar();
}

Eigen::Vector2d YamlFields::vector2(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence() || node.size() != 2) fail(node, field, "expected a list [x, y]");
  return {number(node[0], field + "[0]"), number(node[1], field + "[1]")};
}

Eigen::Vector3d YamlFields::vector3(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence() || node.size() != 3) fail(node, field, "expected a list [x, y, z]");
  return {number(node[0], field + "[0]"), number(node[1], field + "[1]"),
          number(node[2], field + "[2]")};
}

}  // namespace waymark
