#include <waymark/sim/scene_file.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string_view>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <waymark/core/error.h>
#include <waymark/core/image_view.h>
#include <waymark/io/atomic_file.h>
#include <waymark/io/yaml_fields.h>
#include <waymark/sim/board_file.h>
#include <waymark/sim/ground_truth_json.h>
#include <waymark/sim/renderer.h>
#include <waymark/sim/target_print_from_spec.h>

namespace waymark {
namespace {

// Runs `make`, turning the library's InvalidArgument (a bad value) into a FormatError that
// points at the line of `node`.
template <typename Make>
auto at_line(const YamlFields& fields, const YAML::Node& node, const std::string& field,
             Make make) {
  try {
    return make();
  } catch (const InvalidArgument& e) {
    fields.fail(node, field, e.what());
  }
}

Camera parse_camera(const YamlFields& f, const YAML::Node& node) {
  f.expect_map(node, "camera", {"fx", "fy", "cx", "cy", "width", "height", "distortion"});
  const double fx = f.number(f.require(node, "camera", "fx"), "camera.fx");
  const double fy = f.number(f.require(node, "camera", "fy"), "camera.fy");
  const double cx = f.number(f.require(node, "camera", "cx"), "camera.cx");
  const double cy = f.number(f.require(node, "camera", "cy"), "camera.cy");
  const int width = f.integer(f.require(node, "camera", "width"), "camera.width");
  const int height = f.integer(f.require(node, "camera", "height"), "camera.height");
  Distortion d;
  if (const YAML::Node list = node["distortion"]) {
    const std::size_t n = list.IsSequence() ? list.size() : 0;
    if (n != 4 && n != 5 && n != 8) {
      f.fail(list, "camera.distortion",
             "expected a list of 4, 5 or 8 numbers in OpenCV order "
             "[k1, k2, p1, p2, k3, k4, k5, k6]");
    }
    double* slots[8] = {&d.k1, &d.k2, &d.p1, &d.p2, &d.k3, &d.k4, &d.k5, &d.k6};
    for (std::size_t i = 0; i < n; ++i) {
      *slots[i] = f.number(list[i], "camera.distortion[" + std::to_string(i) + "]");
    }
  }
  if (static_cast<double>(width) * height > kMaxImagePixels) {
    f.fail(node, "camera",
           "an image of " + std::to_string(width) + "x" + std::to_string(height) +
               " px is larger than the renderer draws (100 megapixels)");
  }
  return at_line(f, node, "camera", [&] { return Camera(fx, fy, cx, cy, width, height, d); });
}

Rigid3 parse_pose(const YamlFields& f, const YAML::Node& node, const std::string& field) {
  f.expect_map(node, field, {"translation_m", "rpy_deg", "rvec"});
  const Eigen::Vector3d t =
      f.vector3(f.require(node, field, "translation_m"), field + ".translation_m");
  const YAML::Node rpy = node["rpy_deg"];
  const YAML::Node rvec = node["rvec"];
  if (static_cast<bool>(rpy) == static_cast<bool>(rvec)) {
    f.fail(node, field, "give the rotation as exactly one of rpy_deg or rvec");
  }
  if (rpy) return Rigid3::from_rpy_deg(f.vector3(rpy, field + ".rpy_deg"), t);
  return Rigid3::from_rvec_tvec(f.vector3(rvec, field + ".rvec"), t);
}

// A target's spec, or the board file it names (sim/board_file.h), relative to the scene file's
// folder. A bad board file is a FormatError naming its own line.
TargetPrint target_print(const std::string& spec, const std::filesystem::path& base_folder) {
  if (is_yaml_target(spec)) return board_print(load_board_file(base_folder / spec));
  return target_print_from_spec(spec);
}

std::vector<SceneTarget> parse_targets(const YamlFields& f, const YAML::Node& node,
                                       const std::filesystem::path& base_folder) {
  if (!node.IsSequence()) f.fail(node, "targets", "expected a list of targets");
  std::vector<SceneTarget> targets;
  std::set<std::string> names;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node entry = node[i];
    const std::string field = "targets[" + std::to_string(i) + "]";
    f.expect_map(entry, field, {"name", "spec", "pose"});
    SceneTarget target;
    const YAML::Node name = f.require(entry, field, "name");
    target.name = f.text(name, field + ".name");
    if (target.name.empty() || !names.insert(target.name).second) {
      f.fail(name, field + ".name", "'" + target.name + "' must be non-empty and unique");
    }
    const YAML::Node spec = f.require(entry, field, "spec");
    target.print = at_line(f, spec, field + ".spec", [&] {
      return target_print(f.text(spec, field + ".spec"), base_folder);
    });
    target.camera_from_target = parse_pose(f, f.require(entry, field, "pose"), field + ".pose");
    targets.push_back(std::move(target));
  }
  return targets;
}

Background parse_background(const YamlFields& f, const YAML::Node& node,
                            const std::filesystem::path& base_folder) {
  f.expect_map(node, "background", {"kind", "grey", "seed", "path"});
  Background background;
  const YAML::Node kind = f.require(node, "background", "kind");
  const std::string kind_text = f.text(kind, "background.kind");
  if (kind_text == "uniform") {
    background.kind = Background::Kind::kUniform;
  } else if (kind_text == "texture") {
    background.kind = Background::Kind::kTexture;
  } else if (kind_text == "image") {
    background.kind = Background::Kind::kImage;
  } else {
    f.fail(kind, "background.kind", "'" + kind_text + "' is none of uniform, texture, image");
  }
  if (const YAML::Node grey = node["grey"]) background.grey = f.number(grey, "background.grey");
  if (const YAML::Node seed = node["seed"]) {
    if (background.kind != Background::Kind::kTexture) {
      f.fail(seed, "background.seed", "only a texture background has a seed");
    }
    background.texture_seed = static_cast<std::uint64_t>(f.integer(seed, "background.seed"));
  }
  const YAML::Node path = node["path"];
  if (background.kind == Background::Kind::kImage) {
    const YAML::Node required = f.require(node, "background", "path");
    const std::filesystem::path file = base_folder / f.text(required, "background.path");
    // Checked first: OpenCV would log its own warning for a missing file.
    if (std::filesystem::is_regular_file(file)) {
      background.image = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
    }
    if (background.image.empty()) {
      throw IoError(f.file() + ":" + std::to_string(required.Mark().line + 1) +
                    ": background.path: cannot read image '" + file.string() +
                    "'; check that it exists and is a PNG, JPEG or other image OpenCV reads");
    }
  } else if (path) {
    f.fail(path, "background.path", "only an image background has a path");
  }
  at_line(f, node, "background", [&] { background.validate(); });
  return background;
}

Lighting parse_lighting(const YamlFields& f, const YAML::Node& node) {
  f.expect_map(node, "lighting", {"gain", "offset_grey", "gradient", "contrast", "specular"});
  Lighting lighting;
  if (const YAML::Node v = node["gain"]) lighting.gain = f.number(v, "lighting.gain");
  if (const YAML::Node v = node["offset_grey"]) {
    lighting.offset_grey = f.number(v, "lighting.offset_grey");
  }
  if (const YAML::Node v = node["gradient"]) lighting.gradient = f.vector2(v, "lighting.gradient");
  if (const YAML::Node v = node["contrast"]) lighting.contrast = f.number(v, "lighting.contrast");
  if (const YAML::Node s = node["specular"]) {
    const std::string field = "lighting.specular";
    f.expect_map(s, field, {"centre_px", "radius_px", "peak_grey"});
    lighting.specular_centre_px = f.vector2(f.require(s, field, "centre_px"), field + ".centre_px");
    lighting.specular_peak_grey = f.number(f.require(s, field, "peak_grey"), field + ".peak_grey");
    if (const YAML::Node r = s["radius_px"]) {
      lighting.specular_radius_px = f.number(r, field + ".radius_px");
    }
  }
  at_line(f, node, "lighting", [&] { lighting.validate(); });
  return lighting;
}

Blur parse_blur(const YamlFields& f, const YAML::Node& node) {
  f.expect_map(node, "blur", {"gaussian_sigma_px", "motion_length_px", "motion_angle_deg"});
  Blur blur;
  if (const YAML::Node v = node["gaussian_sigma_px"]) {
    blur.gaussian_sigma_px = f.number(v, "blur.gaussian_sigma_px");
  }
  if (const YAML::Node v = node["motion_length_px"]) {
    blur.motion_length_px = f.number(v, "blur.motion_length_px");
  }
  if (const YAML::Node v = node["motion_angle_deg"]) {
    blur.motion_angle_deg = f.number(v, "blur.motion_angle_deg");
  }
  at_line(f, node, "blur", [&] { blur.validate(); });
  return blur;
}

Sharpening parse_sharpening(const YamlFields& f, const YAML::Node& node) {
  f.expect_map(node, "sharpening", {"amount", "radius_px"});
  Sharpening sharpening;
  sharpening.amount = f.number(f.require(node, "sharpening", "amount"), "sharpening.amount");
  if (const YAML::Node v = node["radius_px"]) {
    sharpening.radius_px = f.number(v, "sharpening.radius_px");
  }
  at_line(f, node, "sharpening", [&] { sharpening.validate(); });
  return sharpening;
}

Occluder parse_occluder(const YamlFields& f, const YAML::Node& node, const std::string& field) {
  f.expect_map(node, field, {"polygon_px", "circle", "rectangle", "grey"});
  const double grey = f.number(f.require(node, field, "grey"), field + ".grey");
  const int shapes =
      (node["polygon_px"] ? 1 : 0) + (node["circle"] ? 1 : 0) + (node["rectangle"] ? 1 : 0);
  if (shapes != 1) f.fail(node, field, "give exactly one of polygon_px, circle, rectangle");
  Occluder occluder;
  if (const YAML::Node polygon = node["polygon_px"]) {
    if (!polygon.IsSequence()) f.fail(polygon, field + ".polygon_px", "expected a list of [x, y]");
    occluder.grey = grey;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      occluder.polygon_px.push_back(
          f.vector2(polygon[i], field + ".polygon_px[" + std::to_string(i) + "]"));
    }
  } else if (const YAML::Node circle = node["circle"]) {
    const std::string c = field + ".circle";
    f.expect_map(circle, c, {"centre_px", "radius_px"});
    const Eigen::Vector2d centre = f.vector2(f.require(circle, c, "centre_px"), c + ".centre_px");
    const double radius = f.number(f.require(circle, c, "radius_px"), c + ".radius_px");
    occluder = at_line(f, circle, c, [&] { return Occluder::circle(centre, radius, grey); });
  } else {
    const YAML::Node rectangle = node["rectangle"];
    const std::string r = field + ".rectangle";
    f.expect_map(rectangle, r, {"min_px", "max_px"});
    occluder =
        Occluder::rectangle(f.vector2(f.require(rectangle, r, "min_px"), r + ".min_px"),
                            f.vector2(f.require(rectangle, r, "max_px"), r + ".max_px"), grey);
  }
  at_line(f, node, field, [&] { occluder.validate(); });
  return occluder;
}

std::vector<std::map<std::string, Rigid3>> parse_frames(const YamlFields& f, const YAML::Node& node,
                                                        const std::vector<SceneTarget>& targets) {
  if (!node.IsSequence() || node.size() == 0) {
    f.fail(node, "frames", "expected a non-empty list of frames ({} for the default poses)");
  }
  std::vector<std::map<std::string, Rigid3>> frames;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string field = "frames[" + std::to_string(i) + "]";
    const YAML::Node frame = node[i];
    std::map<std::string, Rigid3> poses;
    if (!(frame.IsMap() && frame.size() == 0)) {
      f.expect_map(frame, field, {"poses"});
      const YAML::Node list = f.require(frame, field, "poses");
      if (!list.IsMap()) f.fail(list, field + ".poses", "expected a map from target name to pose");
      for (const auto& entry : list) {
        const std::string name = entry.first.as<std::string>();
        bool known = false;
        for (const SceneTarget& t : targets) known = known || t.name == name;
        if (!known) {
          f.fail(entry.first, field + ".poses." + name, "no target of that name in targets");
        }
        poses[name] = parse_pose(f, entry.second, field + ".poses." + name);
      }
    }
    frames.push_back(std::move(poses));
  }
  return frames;
}

int parse_int_field(const YamlFields& f, const YAML::Node& root, const std::string& key,
                    int fallback) {
  const YAML::Node node = root[key];
  return node ? f.integer(node, key) : fallback;
}

std::string frame_file_name(int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%04d.png", index);
  return name;
}

SceneSequence parse_root(const YamlFields& f, const YAML::Node& root,
                         const std::filesystem::path& base_folder) {
  f.expect_map(root, "",
               {"camera", "targets", "background", "lighting", "blur", "noise_sigma_grey",
                "sharpening", "occluders", "jpeg_quality", "downscale_factor", "supersample",
                "edge_supersample", "seed", "frames"});
  SceneSequence sequence;
  Scene& scene = sequence.scene;
  scene.camera = parse_camera(f, f.require(root, "", "camera"));
  scene.targets = parse_targets(f, f.require(root, "", "targets"), base_folder);
  if (const YAML::Node n = root["background"]) {
    scene.background = parse_background(f, n, base_folder);
  }
  if (const YAML::Node n = root["lighting"]) scene.lighting = parse_lighting(f, n);
  if (const YAML::Node n = root["blur"]) scene.blur = parse_blur(f, n);
  if (const YAML::Node n = root["noise_sigma_grey"]) {
    scene.noise_sigma_grey = f.number(n, "noise_sigma_grey");
  }
  if (const YAML::Node n = root["sharpening"]) scene.sharpening = parse_sharpening(f, n);
  if (const YAML::Node n = root["occluders"]) {
    if (!n.IsSequence()) f.fail(n, "occluders", "expected a list of occluders");
    for (std::size_t i = 0; i < n.size(); ++i) {
      scene.occluders.push_back(parse_occluder(f, n[i], "occluders[" + std::to_string(i) + "]"));
    }
  }
  scene.jpeg_quality = parse_int_field(f, root, "jpeg_quality", scene.jpeg_quality);
  scene.downscale_factor = parse_int_field(f, root, "downscale_factor", scene.downscale_factor);
  scene.supersample = parse_int_field(f, root, "supersample", scene.supersample);
  scene.edge_supersample = parse_int_field(f, root, "edge_supersample", scene.edge_supersample);
  if (const YAML::Node n = root["seed"]) {
    const int seed = f.integer(n, "seed");
    if (seed < 0) f.fail(n, "seed", "must be >= 0");
    sequence.seed = static_cast<std::uint64_t>(seed);
  }
  if (const YAML::Node n = root["frames"]) {
    sequence.frame_poses = parse_frames(f, n, scene.targets);
  } else {
    sequence.frame_poses.resize(1);
  }
  at_line(f, root, "scene", [&] { scene.validate(); });
  return sequence;
}

}  // namespace

Scene SceneSequence::frame(int index) const {
  if (index < 0 || index >= frame_count()) {
    throw InvalidArgument("frame " + std::to_string(index) + " does not exist; the sequence has " +
                          std::to_string(frame_count()) + " frames");
  }
  Scene out = scene;
  for (SceneTarget& target : out.targets) {
    const auto moved = frame_poses[index].find(target.name);
    if (moved != frame_poses[index].end()) target.camera_from_target = moved->second;
  }
  return out;
}

SceneSequence parse_scene_yaml(const std::string& yaml, const std::string& file_name,
                               const std::filesystem::path& base_folder) {
  try {
    return parse_root(YamlFields(file_name), YAML::Load(yaml), base_folder);
  } catch (const YAML::ParserException& e) {
    throw FormatError(file_name + ":" + std::to_string(e.mark.line + 1) +
                      ": not valid YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    // What the field readers do not catch themselves, e.g. a list used as a map key.
    throw FormatError(file_name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

SceneSequence load_scene_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw IoError("cannot open scene file '" + path.string() + "'; check the path");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene_yaml(text.str(), path.string(), path.parent_path());
}

RenderSummary render_scene_file(const std::filesystem::path& scene_path,
                                const std::filesystem::path& out_folder,
                                std::optional<std::uint64_t> seed) {
  SceneSequence sequence = load_scene_file(scene_path);
  if (seed) sequence.seed = *seed;
  // Every frame checked before anything is written: a bad frame 7 must not leave frames 0..6
  // of a new run beside the ground truth of an old one.
  for (int i = 0; i < sequence.frame_count(); ++i) sequence.frame(i).validate();
  std::error_code error;
  std::filesystem::create_directories(out_folder, error);
  if (error) {
    throw IoError("cannot create output folder '" + out_folder.string() + "': " + error.message());
  }
  std::vector<nlohmann::json> frames;
  for (int i = 0; i < sequence.frame_count(); ++i) {
    const RenderedImage rendered = render(sequence.frame(i), sequence.frame_seed(i));
    std::vector<std::uint8_t> png;
    if (!cv::imencode(".png", rendered.gray, png)) {
      throw IoError("the PNG encoder failed on frame " + std::to_string(i));
    }
    const std::string name = frame_file_name(i);
    write_file_atomically(out_folder / name,
                          std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    frames.push_back({{"index", i},
                      {"image", name},
                      {"seed", sequence.frame_seed(i)},
                      {"targets", targets_truth_json(rendered.truth)}});
  }
  // One frame per line: readable, and easy to diff or grep, without a line per number.
  std::string truth = "{\"scene\": " + nlohmann::json(scene_path.string()).dump() +
                      ", \"image_width\": " + std::to_string(sequence.scene.camera.width_px()) +
                      ", \"image_height\": " + std::to_string(sequence.scene.camera.height_px()) +
                      ", \"frames\": [\n";
  for (std::size_t i = 0; i < frames.size(); ++i) {
    truth += frames[i].dump() + (i + 1 < frames.size() ? ",\n" : "\n");
  }
  truth += "]}\n";
  RenderSummary summary;
  summary.frames = sequence.frame_count();
  summary.ground_truth = out_folder / "ground_truth.json";
  write_file_atomically(summary.ground_truth, truth);
  return summary;
}

}  // namespace waymark
