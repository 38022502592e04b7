// Section 5: poses on data the project did not make, ViSP's AprilTag images (visp_apriltag.h):
// the renders against their true poses, the photo against ViSP's own estimate.

#include <algorithm>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "pose_error.h"
#include "pose_method.h"
#include "sections.h"
#include "statistics.h"
#include "visp_apriltag.h"

namespace waymark::bench {
namespace {

struct Errors {
  int tags = 0;
  std::vector<double> translation_mm, translation_pct, rotation_deg;
  Eigen::Vector2d lateral_sum_px = Eigen::Vector2d::Zero();
  void add(const Errors& other) {
    tags += other.tags;
    for (auto [to, from] : {std::pair{&translation_mm, &other.translation_mm},
                            std::pair{&translation_pct, &other.translation_pct},
                            std::pair{&rotation_deg, &other.rotation_deg}})
      to->insert(to->end(), from->begin(), from->end());
    lateral_sum_px += other.lateral_sum_px;
  }
};

// The largest value, NaN for none (quantile 1).
double max_of(const std::vector<double>& v) { return quantile(v, 1); }

// Each tag's pose from `method` against its truth. Tags of one size share an estimator (the
// methods take one side per estimator); a tag is scored on the estimate of its id.
Errors run_image(const PoseMethod& method, const VispImage& image) {
  std::map<double, std::vector<const VispTag*>> by_side;
  for (const VispTag& tag : image.tags) by_side[tag.printed_side_m].push_back(&tag);
  Errors errors;
  for (const auto& [side_m, tags] : by_side) {
    const std::vector<MarkerPoseEstimate> estimates =
        method.make(image.family, image.camera, side_m)(image.gray);
    for (const VispTag* tag : tags) {
      ++errors.tags;
      const auto found = std::find_if(estimates.begin(), estimates.end(),
                                      [&](const auto& e) { return e.id == tag->id; });
      if (found == estimates.end()) continue;
      const PoseError e =
          pose_error(image.camera, found->camera_from_marker, tag->camera_from_marker);
      errors.translation_mm.push_back(e.translation_mm);
      errors.translation_pct.push_back(e.translation_pct);
      errors.rotation_deg.push_back(e.rotation_deg);
      errors.lateral_sum_px += e.lateral_px;
    }
  }
  return errors;
}

nlohmann::json row(std::ostream& out, const std::string& set, const std::string& family,
                   const std::string& method, const Errors& e) {
  const int found = static_cast<int>(e.translation_mm.size());
  const Eigen::Vector2d lateral = e.lateral_sum_px / std::max(found, 1);
  out << "| " << family << " | " << method << " | " << found << "/" << e.tags << " | "
      << fixed(median(e.translation_mm), 2) << " | " << fixed(max_of(e.translation_mm), 2) << " | "
      << fixed(median(e.translation_pct), 3) << " | " << fixed(max_of(e.translation_pct), 3)
      << " | " << fixed(median(e.rotation_deg), 3) << " | " << fixed(max_of(e.rotation_deg), 3)
      << " | " << fixed(lateral.x(), 3) << ", " << fixed(lateral.y(), 3) << " |\n";
  return {{"set", set},
          {"family", family},
          {"method", method},
          {"tags", e.tags},
          {"found", found},
          {"translation_median_mm", median(e.translation_mm)},
          {"translation_max_mm", max_of(e.translation_mm)},
          {"translation_median_pct", median(e.translation_pct)},
          {"translation_max_pct", max_of(e.translation_pct)},
          {"rotation_median_deg", median(e.rotation_deg)},
          {"rotation_max_deg", max_of(e.rotation_deg)},
          {"mean_lateral_px", {lateral.x(), lateral.y()}}};
}

const char* kHeader =
    "| family | method | found | t median mm | t max mm | t median % | t max % | rot median deg | "
    "rot max deg | lateral px |\n"
    "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";

void run_renders(const std::vector<PoseMethod>& methods, int width_px, int height_px,
                 nlohmann::json& cells, std::ostream& out) {
  const std::string set = std::to_string(width_px) + "x" + std::to_string(height_px);
  std::cerr << "visp: renders at " << set << "\n";
  const std::vector<VispImage> images = visp_renders(width_px, height_px);
  out << "### Renders at " << set << " (" << images.front().camera.fx_px()
      << " px focal length)\n\n"
      << kHeader;
  std::map<std::string, Errors> all;
  for (const VispImage& image : images) {
    for (const PoseMethod& m : methods) {
      if (!m.reads(image.family)) continue;
      const Errors e = run_image(m, image);
      all[m.name].add(e);
      cells.push_back(row(out, set, image.family, m.name, e));
    }
  }
  for (const PoseMethod& m : methods) {
    if (all.count(m.name)) cells.push_back(row(out, set, "all read", m.name, all[m.name]));
  }
  out << "\n" << std::flush;
}

void run_photo(const std::vector<PoseMethod>& methods, nlohmann::json& cells, std::ostream& out) {
  std::cerr << "visp: photo\n";
  const VispImage image = visp_photo();
  out << "### Photo AprilTag.pgm: agreement with ViSP's own estimate, not accuracy\n\n" << kHeader;
  for (const PoseMethod& m : methods) {
    if (m.reads(image.family))
      cells.push_back(row(out, "photo", image.family, m.name, run_image(m, image)));
  }
  out << "\n" << std::flush;
}

}  // namespace

nlohmann::json run_visp(Mode mode, std::ostream& out) {
  const std::vector<PoseMethod> methods = single_marker_pose_methods();
  out << "## 5. Poses on ViSP's AprilTag images (visp-images-data)\n\n"
      << "Data we did not make (bench/common/visp_apriltag.h). Renders: one image per AprilTag "
         "family, five tags (ids 0..2 of ViSP tag size 0.25 m, ids 3 and 4 0.125 m, times "
         "ViSP's tagSizeScales for the border square; each method is given waymark's printed "
         "side or, for libapriltag's estimate_tag_pose, the border square), scored against "
         "ViSP's true poses cMo_<id>.txt (the 1920x1080 renders share the 640x480 scene and "
         "poses) with ViSP's intrinsics (testAprilTag.cpp at 640x480, perfApriltagDetection.cpp "
         "at 1920x1080). Photo: twelve 53 mm tag36h11, scored against ViSP's "
         "ground_truth_pose.txt, which is ViSP's own estimate (HOMOGRAPHY_VIRTUAL_VS): it "
         "measures agreement with ViSP. Translation |t - t_true| in mm and % of the distance, "
         "rotation angle between the two in degrees; median and maximum over the tags found "
         "(right id). `all read`: every family the method reads. `lateral px`: mean signed error "
         "of the centre across the line of sight.\n\n";
  nlohmann::json cells = nlohmann::json::array();
  run_renders(methods, 640, 480, cells, out);
  if (mode != Mode::kSmoke) run_renders(methods, 1920, 1080, cells, out);
  run_photo(methods, cells, out);
  return cells;
}

}  // namespace waymark::bench
