#include <waymark/maps/marker_map_file.h>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include <waymark/core/error.h>
#include <waymark/io/atomic_file.h>
#include <waymark/io/yaml_fields.h>
#include <waymark/markers/marker_geometry.h>

namespace waymark {
namespace {

// How far a quaternion's length may be from 1: four written digits (0.7071) are 3e-5 off, and a
// value further off than this is more likely a typo than rounding.
constexpr double kQuaternionNormTolerance = 1e-3;

const MarkerFamily& parse_family(const YamlFields& f, const YAML::Node& node,
                                 const std::string& field) {
  const std::string name = f.text(node, field);
  try {
    return marker_family(name);
  } catch (const InvalidArgument& e) {
    f.fail(node, field, e.what());
  }
}

int parse_id(const YamlFields& f, const YAML::Node& node, const std::string& field,
             const MarkerFamily& family) {
  const int id = f.integer(node, field);
  if (!family.has_id(id)) {
    f.fail(node, field,
           std::string(family.name()) + " has ids 0 to " + std::to_string(family.code_count() - 1) +
               " (got " + std::to_string(id) + ")");
  }
  return id;
}

double parse_side_m(const YamlFields& f, const YAML::Node& node, const std::string& field,
                    const MarkerFamily& family) {
  const YAML::Node printed = node["side_m"];
  const YAML::Node border = node["border_side_m"];
  if (printed && border) {
    f.fail(border, field + ".border_side_m", "give one of side_m and border_side_m, not both");
  }
  if (!printed && !border) {
    f.fail(node, field + ".side_m", "missing; give side_m (or border_side_m)");
  }
  const YAML::Node given = printed ? printed : border;
  const std::string given_field = field + (printed ? ".side_m" : ".border_side_m");
  const double side_m = f.number(given, given_field);
  if (!(side_m > 0)) f.fail(given, given_field, "must be a positive length in metres");
  return printed ? side_m : printed_side_m(family, side_m);
}

Eigen::Quaterniond parse_quaternion(const YamlFields& f, const YAML::Node& node,
                                    const std::string& field) {
  if (!node.IsSequence() || node.size() != 4) f.fail(node, field, "expected a list [w, x, y, z]");
  Eigen::Vector4d wxyz;
  for (int i = 0; i < 4; ++i) wxyz[i] = f.number(node[i], field + "[" + std::to_string(i) + "]");
  if (std::abs(wxyz.norm() - 1) > kQuaternionNormTolerance) {
    f.fail(node, field,
           "expected a unit quaternion (length " + std::to_string(wxyz.norm()) +
               "); the identity is [1, 0, 0, 0]");
  }
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized();
}

Rigid3 parse_pose(const YamlFields& f, const YAML::Node& node, const std::string& field) {
  f.expect_map(node, field, {"translation_m", "quaternion_wxyz"});
  const Eigen::Vector3d translation_m =
      f.vector3(f.require(node, field, "translation_m"), field + ".translation_m");
  const Eigen::Quaterniond rotation =
      parse_quaternion(f, f.require(node, field, "quaternion_wxyz"), field + ".quaternion_wxyz");
  return Rigid3(rotation, translation_m);
}

std::vector<std::pair<std::string, std::string>> parse_metadata(const YamlFields& f,
                                                                const YAML::Node& node,
                                                                const std::string& field) {
  if (!node.IsMap()) f.fail(node, field, "expected a map of keys to text, e.g. {station: dock A}");
  std::vector<std::pair<std::string, std::string>> metadata;
  for (const auto& entry : node) {
    const std::string key = f.text(entry.first, field);
    metadata.emplace_back(key, f.text(entry.second, field + "." + key));
  }
  return metadata;
}

MapMarker parse_marker(const YamlFields& f, const YAML::Node& node, const std::string& field) {
  f.expect_map(node, field,
               {"family", "id", "side_m", "border_side_m", "map_from_marker", "metadata"});
  MapMarker marker;
  marker.family = &parse_family(f, f.require(node, field, "family"), field + ".family");
  marker.id = parse_id(f, f.require(node, field, "id"), field + ".id", *marker.family);
  marker.side_m = parse_side_m(f, node, field, *marker.family);
  marker.map_from_marker =
      parse_pose(f, f.require(node, field, "map_from_marker"), field + ".map_from_marker");
  if (const YAML::Node metadata = node["metadata"]) {
    marker.metadata = parse_metadata(f, metadata, field + ".metadata");
  }
  return marker;
}

void parse_points(const YamlFields& f, const YAML::Node& list, MarkerMap& map) {
  if (!list.IsSequence()) f.fail(list, "points", "expected a list of {name, in_map_m}");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string field = "points[" + std::to_string(i) + "]";
    f.expect_map(list[i], field, {"name", "in_map_m"});
    const YAML::Node name = f.require(list[i], field, "name");
    MapPoint point{f.text(name, field + ".name"),
                   f.vector3(f.require(list[i], field, "in_map_m"), field + ".in_map_m")};
    try {
      map.add_point(std::move(point));
    } catch (const InvalidArgument& e) {  // an empty or repeated name
      f.fail(name, field + ".name", e.what());
    }
  }
}

MarkerMap parse_root(const YamlFields& f, const YAML::Node& root) {
  f.expect_map(root, "", {"markers", "points"});
  const YAML::Node list = f.require(root, "", "markers");
  if (!list.IsSequence() || list.size() == 0) {
    f.fail(list, "markers", "expected a list of at least one marker");
  }
  MarkerMap map;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string field = "markers[" + std::to_string(i) + "]";
    MapMarker marker = parse_marker(f, list[i], field);
    if (map.find(*marker.family, marker.id) != nullptr) {
      f.fail(list[i]["id"], field + ".id",
             std::string(marker.family->name()) + " id " + std::to_string(marker.id) +
                 " is already in the map; each marker may appear once");
    }
    try {
      map.add(std::move(marker));
    } catch (const InvalidArgument& e) {  // what the fields alone do not show (metadata keys)
      f.fail(list[i], field, e.what());
    }
  }
  if (const YAML::Node points = root["points"]) parse_points(f, points, map);
  return map;
}

// The shortest text that reads back as the same double (std::to_chars without a precision):
// 0.05 stays 0.05, where 17 fixed digits would write 0.050000000000000003.
std::string round_trip_text(double value) {
  std::array<char, 32> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), value).ptr;
  return std::string(text.data(), end);
}

void emit_numbers(YAML::Emitter& out, const double* values, int count) {
  out << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < count; ++i) out << round_trip_text(values[i]);
  out << YAML::EndSeq;
}

void emit_marker(YAML::Emitter& out, const MapMarker& m) {
  out << YAML::BeginMap;
  out << YAML::Key << "family" << YAML::Value << std::string(m.family->name());
  out << YAML::Key << "id" << YAML::Value << m.id;
  out << YAML::Key << "side_m" << YAML::Value << round_trip_text(m.side_m);
  out << YAML::Key << "map_from_marker" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "translation_m" << YAML::Value;
  emit_numbers(out, m.map_from_marker.translation_m().data(), 3);
  out << YAML::Key << "quaternion_wxyz" << YAML::Value;
  const Eigen::Vector4d wxyz = m.map_from_marker.quaternion_wxyz();
  emit_numbers(out, wxyz.data(), 4);
  out << YAML::EndMap;
  if (!m.metadata.empty()) {
    // Every value quoted, so that text such as "7" or "yes" comes back as the same text.
    out << YAML::Key << "metadata" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& [key, value] : m.metadata) {
      out << YAML::Key << YAML::DoubleQuoted << key << YAML::Value << YAML::DoubleQuoted << value;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

}  // namespace

std::string marker_map_yaml(const MarkerMap& map) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "markers" << YAML::Value << YAML::BeginSeq;
  for (const MapMarker& m : map.markers()) emit_marker(out, m);
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void save_marker_map(const MarkerMap& map, const std::filesystem::path& path) {
  write_file_atomically(path, marker_map_yaml(map));
}

MarkerMap parse_marker_map_yaml(const std::string& yaml, const std::string& file_name) {
  try {
    return parse_root(YamlFields(file_name), YAML::Load(yaml));
  } catch (const YAML::Exception& e) {
    // Not valid YAML, or what the field readers do not catch themselves.
    throw FormatError(file_name + ":" + std::to_string(e.mark.line + 1) +
                      ": not a valid map file: " + e.msg);
  }
}

MarkerMap load_marker_map(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open map file '" + path.string() + "'; check the path");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_marker_map_yaml(text.str(), path.string());
}

}  // namespace waymark
