#include <waymark/sim/ground_truth_json.h>

#include <cmath>

namespace waymark {

nlohmann::json target_truth_json(const TargetTruth& truth) {
  nlohmann::json keypoints = nlohmann::json::array();
  for (const Eigen::Vector2d& p : truth.keypoints_px) {
    if (std::isfinite(p.x()) && std::isfinite(p.y())) {
      keypoints.push_back({p.x(), p.y()});
    } else {
      keypoints.push_back(nullptr);
    }
  }
  nlohmann::json visible = nlohmann::json::array();
  for (bool v : truth.keypoint_visible) visible.push_back(v);
  const Eigen::Vector3d rvec = truth.camera_from_target.rvec();
  const Eigen::Vector3d& tvec = truth.camera_from_target.translation_m();
  return {{"name", truth.name},
          {"keypoints_px", keypoints},
          {"keypoint_visible", visible},
          {"rvec", {rvec.x(), rvec.y(), rvec.z()}},
          {"tvec_m", {tvec.x(), tvec.y(), tvec.z()}}};
}

nlohmann::json targets_truth_json(const std::vector<TargetTruth>& truth) {
  nlohmann::json targets = nlohmann::json::array();
  for (const TargetTruth& t : truth) targets.push_back(target_truth_json(t));
  return targets;
}

}  // namespace waymark
