#include "sheet_pose.h"

#include <memory>

#include <opencv2/calib3d.hpp>

#include <waymark/core/image_view.h>
#include <waymark/detect/marker_detector.h>
#include <waymark/maps/map_pose.h>
#include <waymark/maps/marker_map.h>
#include <waymark/markers/family.h>
#include <waymark/markers/marker_geometry.h>

namespace waymark::bench {
namespace {

bool on_layout(const SheetLayout& layout, const std::string& family, int id) {
  return family == layout.family && id >= 0 &&
         id < static_cast<int>(layout.centres_on_sheet.size());
}

MarkerMap map_of(const SheetLayout& layout) {
  MarkerMap map;
  const MarkerFamily& family = marker_family(layout.family);
  for (std::size_t i = 0; i < layout.centres_on_sheet.size(); ++i) {
    map.add(MapMarker{&family,
                      static_cast<int>(i),
                      layout.side_m,
                      Rigid3(Eigen::Quaterniond::Identity(), layout.centres_on_sheet[i]),
                      {}});
  }
  return map;
}

}  // namespace

SheetPoseMethod waymark_sheet_pose_method(const SheetLayout& layout) {
  SheetPoseMethod method;
  method.name = "waymark_map";
  method.settings =
      "waymark::MarkerDetector (default options) + solve_map_pose (default options) on a map of "
      "the sheet";
  method.make = [layout](const Camera& camera) {
    MarkerDetectorOptions options;
    options.families = {layout.family};
    auto detector = std::make_shared<const MarkerDetector>(options);
    auto map = std::make_shared<const MarkerMap>(map_of(layout));
    return SheetPoseFn(
        [detector, map, camera](const cv::Mat& gray) -> std::optional<SheetPoseEstimate> {
          const std::vector<MarkerDetection> detections = detector->detect(view_of(gray));
          const std::optional<MapPose> pose = solve_map_pose(camera, *map, detections);
          if (!pose) return std::nullopt;
          SheetPoseEstimate estimate{pose->camera_from_map, {}};
          for (const MapMarkerFit& fit : pose->used) {
            const MarkerDetection& d = detections.at(fit.detection);
            estimate.markers.push_back({std::string(d.family->name()), d.id, d.corners_px});
          }
          return estimate;
        });
  };
  return method;
}

SheetPoseMethod pnp_sheet_pose_method(const Method& detector, const std::string& name,
                                      const std::string& settings, const SheetLayout& layout) {
  SheetPoseMethod method;
  method.name = name;
  method.settings = settings;
  method.make = [detector, layout](const Camera& camera) {
    const DetectFn detect = detector.for_families({layout.family});
    return SheetPoseFn(
        [detect, layout, camera](const cv::Mat& gray) -> std::optional<SheetPoseEstimate> {
          SheetPoseEstimate estimate;
          std::vector<cv::Point3d> object;
          std::vector<cv::Point2d> image;
          for (const Detection& d : detect(gray)) {
            if (!on_layout(layout, d.family, d.id)) continue;
            const auto corners = marker_corners_in_marker(layout.side_m);
            for (int k = 0; k < 4; ++k) {
              const Eigen::Vector3d p = layout.centres_on_sheet[static_cast<std::size_t>(d.id)] +
                                        corners[static_cast<std::size_t>(k)];
              object.emplace_back(p.x(), p.y(), p.z());
              image.emplace_back(d.corners_px[static_cast<std::size_t>(k)].x(),
                                 d.corners_px[static_cast<std::size_t>(k)].y());
            }
            estimate.markers.push_back(d);
          }
          if (estimate.markers.empty()) return std::nullopt;
          cv::Mat rvec;
          cv::Mat tvec;
          if (!cv::solvePnP(object, image, camera.camera_matrix(), camera.distortion_coefficients(),
                            rvec, tvec, false, cv::SOLVEPNP_ITERATIVE)) {
            return std::nullopt;
          }
          estimate.camera_from_sheet =
              Rigid3::from_rvec_tvec({rvec.at<double>(0), rvec.at<double>(1), rvec.at<double>(2)},
                                     {tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2)});
          return estimate;
        });
  };
  return method;
}

std::optional<Eigen::Vector3d> marker_centre_on_sheet(const Camera& camera,
                                                      const Rigid3& camera_from_sheet,
                                                      const Quad& corners_px) {
  const Eigen::Vector3d normal = camera_from_sheet.rotation() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d& origin = camera_from_sheet.translation_m();
  const Rigid3 sheet_from_camera = camera_from_sheet.inverse();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector2d& px : corners_px) {
    const Eigen::Vector3d ray = camera.ray(px);
    const double along = normal.dot(ray);
    if (std::abs(along) < 1e-12) return std::nullopt;
    const double scale = normal.dot(origin) / along;
    if (!(scale > 0)) return std::nullopt;
    sum += sheet_from_camera * (scale * ray);
  }
  return sum / 4;
}

}  // namespace waymark::bench
