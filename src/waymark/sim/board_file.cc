#include <waymark/sim/board_file.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include <waymark/core/error.h>
#include <waymark/core/units.h>
#include <waymark/io/yaml_fields.h>

namespace waymark {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open board file '" + path.string() + "'; check the path");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A length in metres. A value with a unit ("40mm") is named as such: the spec strings take units,
// files take metres, and the message says which.
double parse_length_field(const YamlFields& f, const YAML::Node& root, const std::string& key) {
  const YAML::Node node = f.require(root, "", key);
  double value = 0;
  if (node.IsScalar() && !YAML::convert<double>::decode(node, value)) {
    f.fail(node, key,
           "'" + node.Scalar() + "' is not a number; lengths in board files are in metres " +
               "without a unit (0.04, not 40mm)");
  }
  value = f.number(node, key);
  if (!(value > 0)) f.fail(node, key, "must be a positive length in metres");
  return value;
}

BoardSpec parse_root(const YamlFields& f, const YAML::Node& root) {
  if (!root.IsMap()) {
    f.fail(root, "", "expected a board: a map with type, cols, rows, the sizes and family");
  }
  const YAML::Node type_node = f.require(root, "", "type");
  const std::string type = f.text(type_node, "type");
  if (type != "charuco" && type != "grid") {
    f.fail(type_node, "type", "'" + type + "' is no board type; expected charuco or grid");
  }
  const bool charuco = type == "charuco";
  if (charuco) {
    f.expect_map(root, "", {"type", "cols", "rows", "square_m", "marker_m", "family"});
  } else {
    f.expect_map(root, "", {"type", "cols", "rows", "marker_m", "gap_m", "family"});
  }
  const int cols = f.integer(f.require(root, "", "cols"), "cols");
  const int rows = f.integer(f.require(root, "", "rows"), "rows");
  const double first_m = parse_length_field(f, root, charuco ? "square_m" : "marker_m");
  const double second_m = parse_length_field(f, root, charuco ? "marker_m" : "gap_m");
  const std::string family = f.text(f.require(root, "", "family"), "family");
  try {
    if (charuco) {
      const CharucoBoardSpec board{cols, rows, first_m, second_m, family};
      board.validate();
      return board;
    }
    const GridBoardSpec board{cols, rows, first_m, second_m, family};
    board.validate();
    return board;
  } catch (const InvalidArgument& e) {
    f.fail(type_node, "type", e.what());
  }
}

}  // namespace

bool is_yaml_target(const std::string& target) {
  std::string lower = target;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower.ends_with(".yaml") || lower.ends_with(".yml");
}

bool is_board_file(const std::filesystem::path& path) {
  try {
    const YAML::Node root = YAML::Load(read_text(path));
    return root.IsMap() && root["type"];
  } catch (const Error&) {
    return false;
  } catch (const YAML::Exception&) {
    return false;
  }
}

BoardSpec parse_board_yaml(const std::string& yaml, const std::string& file_name) {
  try {
    return parse_root(YamlFields(file_name), YAML::Load(yaml));
  } catch (const YAML::Exception& e) {
    // Not valid YAML, or what the field readers do not catch themselves.
    throw FormatError(file_name + ":" + std::to_string(e.mark.line + 1) +
                      ": not a valid board file: " + e.msg);
  }
}

BoardSpec load_board_file(const std::filesystem::path& path) {
  return parse_board_yaml(read_text(path), path.string());
}

std::string board_spec_text(const BoardSpec& board) {
  if (const auto* charuco = std::get_if<CharucoBoardSpec>(&board)) {
    return "charuco:" + std::to_string(charuco->squares_x) + "x" +
           std::to_string(charuco->squares_y) + ":" + format_length(charuco->square_m) + ":" +
           format_length(charuco->marker_m) + ":" + charuco->family;
  }
  const GridBoardSpec& grid = std::get<GridBoardSpec>(board);
  return "grid:" + std::to_string(grid.markers_x) + "x" + std::to_string(grid.markers_y) + ":" +
         format_length(grid.marker_m) + ":" + format_length(grid.gap_m) + ":" + grid.family;
}

}  // namespace waymark
