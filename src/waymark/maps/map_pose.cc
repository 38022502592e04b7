#include <waymark/maps/map_pose.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <opencv2/calib3d.hpp>

#include <waymark/core/error.h>
#include <waymark/markers/marker_geometry.h>
#include <waymark/pose/planar_pose.h>

namespace waymark {
namespace {

// A seen map marker: its detection, its corners in the map frame and the pixels they were seen at.
struct Sighting {
  std::size_t detection = 0;
  const MapMarker* marker = nullptr;
  std::vector<Eigen::Vector3d> corners_in_map;
  std::vector<Eigen::Vector2d> corners_px;
  std::optional<MarkerPose> own_pose;  // nullopt when its corners give no pose (degenerate)
};

struct Hypothesis {
  Rigid3 camera_from_map;
  std::vector<std::size_t> inliers;  // indices into the sightings
  double inlier_sum_sq_px2 = std::numeric_limits<double>::infinity();
};

constexpr double kResidualDofPerPoint = 2;
constexpr int kPoseDof = 6;

std::vector<Sighting> map_sightings(const MarkerMap& map,
                                    const std::vector<MarkerDetection>& detections) {
  std::vector<Sighting> sightings;
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const MarkerDetection& d = detections[i];
    const MapMarker* marker = map.find(*d.family, d.id);
    if (marker == nullptr) continue;
    Sighting s{i, marker, {}, {d.corners_px.begin(), d.corners_px.end()}, std::nullopt};
    for (const Eigen::Vector3d& c : marker_corners_in_marker(marker->side_m)) {
      s.corners_in_map.push_back(marker->map_from_marker * c);
    }
    sightings.push_back(std::move(s));
  }
  return sightings;
}

double sighting_rms_px(const Camera& camera, const Rigid3& camera_from_map, const Sighting& s) {
  return reprojection_rms_px(camera, camera_from_map, s.corners_in_map, s.corners_px);
}

std::vector<std::size_t> agreeing(const Camera& camera, const Rigid3& camera_from_map,
                                  const std::vector<Sighting>& sightings, double max_rms_px) {
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < sightings.size(); ++i) {
    if (sighting_rms_px(camera, camera_from_map, sightings[i]) < max_rms_px) indices.push_back(i);
  }
  return indices;
}

// Levenberg-Marquardt through the distortion model on the corners of `indices`.
Rigid3 refine(const Camera& camera, const Rigid3& camera_from_map,
              const std::vector<Sighting>& sightings, const std::vector<std::size_t>& indices) {
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (std::size_t i : indices) {
    for (std::size_t c = 0; c < 4; ++c) {
      const Eigen::Vector3d& p = sightings[i].corners_in_map[c];
      object.emplace_back(p.x(), p.y(), p.z());
      image.emplace_back(sightings[i].corners_px[c].x(), sightings[i].corners_px[c].y());
    }
  }
  const Eigen::Vector3d r = camera_from_map.rvec();
  const Eigen::Vector3d& t = camera_from_map.translation_m();
  cv::Mat rvec = (cv::Mat_<double>(3, 1) << r.x(), r.y(), r.z());
  cv::Mat tvec = (cv::Mat_<double>(3, 1) << t.x(), t.y(), t.z());
  cv::solvePnPRefineLM(object, image, camera.camera_matrix(), camera.distortion_coefficients(),
                       rvec, tvec);
  return Rigid3::from_rvec_tvec({rvec.at<double>(0), rvec.at<double>(1), rvec.at<double>(2)},
                                {tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2)});
}

double sum_sq_px2(const Camera& camera, const Rigid3& camera_from_map,
                  const std::vector<Sighting>& sightings, const std::vector<std::size_t>& indices) {
  double sum = 0;
  for (std::size_t i : indices) {
    const double rms = sighting_rms_px(camera, camera_from_map, sightings[i]);
    sum += 4 * rms * rms;
  }
  return sum;
}

// Step 2 of map_pose.h for one start: agree loosely, refine, agree tightly, refine.
Hypothesis grow(const Camera& camera, const Rigid3& start, const std::vector<Sighting>& sightings,
                const MapPoseOptions& options) {
  Hypothesis h;
  const std::vector<std::size_t> candidates =
      agreeing(camera, start, sightings, options.candidate_rms_px);
  if (candidates.empty()) return h;
  const Rigid3 coarse = refine(camera, start, sightings, candidates);
  h.inliers = agreeing(camera, coarse, sightings, options.inlier_rms_px);
  if (h.inliers.empty()) return h;
  h.camera_from_map = refine(camera, coarse, sightings, h.inliers);
  // The final fit may push a marker of the set just over the threshold; it stays out then.
  h.inliers = agreeing(camera, h.camera_from_map, sightings, options.inlier_rms_px);
  h.inlier_sum_sq_px2 = sum_sq_px2(camera, h.camera_from_map, sightings, h.inliers);
  return h;
}

bool better(const Hypothesis& a, const Hypothesis& b) {
  if (a.inliers.size() != b.inliers.size()) return a.inliers.size() > b.inliers.size();
  return a.inlier_sum_sq_px2 < b.inlier_sum_sq_px2;
}

Hypothesis best_hypothesis(const Camera& camera, std::vector<Sighting>& sightings,
                           const MapPoseOptions& options) {
  Hypothesis best;
  for (Sighting& s : sightings) {
    // Every marker within inlier_rms_px of one refined pose: that is the joint minimum, which
    // the other starts could only reach again (halves the solve time on a fully seen map).
    if (best.inliers.size() == sightings.size()) break;
    try {
      s.own_pose = solve_marker_pose(
          camera, {s.corners_px[0], s.corners_px[1], s.corners_px[2], s.corners_px[3]},
          s.marker->side_m, options.marker);
    } catch (const InvalidArgument&) {
      continue;  // degenerate corners: no hypothesis, and the marker is still checked
    }
    const Rigid3 marker_from_map = s.marker->map_from_marker.inverse();
    for (const MarkerPoseSolution* solution : {&s.own_pose->best, &s.own_pose->alternative}) {
      const Hypothesis h =
          grow(camera, solution->camera_from_marker * marker_from_map, sightings, options);
      if (better(h, best)) best = h;
    }
  }
  return best;
}

MapPose make_result(const Camera& camera, const std::vector<Sighting>& sightings,
                    const Hypothesis& h, const MapPoseOptions& options) {
  MapPose pose;
  pose.camera_from_map = h.camera_from_map;
  std::vector<Eigen::Vector3d> points_in_map;
  for (std::size_t i = 0; i < sightings.size(); ++i) {
    const Sighting& s = sightings[i];
    const MapMarkerFit fit{s.detection, s.marker, sighting_rms_px(camera, h.camera_from_map, s)};
    const bool used = std::find(h.inliers.begin(), h.inliers.end(), i) != h.inliers.end();
    (used ? pose.used : pose.rejected).push_back(fit);
    if (used)
      points_in_map.insert(points_in_map.end(), s.corners_in_map.begin(), s.corners_in_map.end());
  }
  const double points = static_cast<double>(points_in_map.size());
  pose.reprojection_rms_px = std::sqrt(h.inlier_sum_sq_px2 / points);
  pose.corner_sigma_px = options.marker.corner_sigma_px;
  if (options.marker.sigma_from_residuals) {
    const double dof = kResidualDofPerPoint * points - kPoseDof;
    pose.corner_sigma_px = std::max(pose.corner_sigma_px, std::sqrt(h.inlier_sum_sq_px2 / dof));
  }
  pose.covariance =
      pose_covariance(camera, pose.camera_from_map, points_in_map, pose.corner_sigma_px);
  pose.sigma = pose_sigma(pose.covariance, pose.camera_from_map);
  const Sighting& first = sightings[h.inliers.front()];
  pose.ambiguous = h.inliers.size() == 1 && first.own_pose && first.own_pose->ambiguous;
  return pose;
}

}  // namespace

void MapPoseOptions::validate() const {
  if (!(candidate_rms_px > 0) || !std::isfinite(candidate_rms_px)) {
    throw InvalidArgument("MapPoseOptions::candidate_rms_px must be positive pixels (got " +
                          std::to_string(candidate_rms_px) + ")");
  }
  if (!(inlier_rms_px > 0) || !(inlier_rms_px <= candidate_rms_px)) {
    throw InvalidArgument(
        "MapPoseOptions::inlier_rms_px must be positive and at most "
        "candidate_rms_px (got " +
        std::to_string(inlier_rms_px) + ")");
  }
  marker.validate();
}

std::optional<MapPose> solve_map_pose(const Camera& camera, const MarkerMap& map,
                                      const std::vector<MarkerDetection>& detections,
                                      const MapPoseOptions& options) {
  options.validate();
  std::vector<Sighting> sightings = map_sightings(map, detections);
  if (sightings.empty()) return std::nullopt;
  const Hypothesis best = best_hypothesis(camera, sightings, options);
  if (best.inliers.empty()) return std::nullopt;
  return make_result(camera, sightings, best, options);
}

}  // namespace waymark
