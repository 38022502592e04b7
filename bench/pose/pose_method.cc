// The pose estimators under test, each converted to waymark's marker frame and pixels.
//
// OpenCV's SOLVEPNP_IPPE_SQUARE takes the object points in the order its documentation fixes:
// (-s/2, s/2, 0), (s/2, s/2, 0), (s/2, -s/2, 0), (-s/2, -s/2, 0), that is waymark's marker frame
// (x right, y up, z out of the face) with the corners TL, TR, BR, BL as printed
// (marker_corners_in_marker). The corner wrappers (bench/common/marker_method.h) give exactly
// those corners in OpenCV's pixel convention, so its rvec/tvec is camera_from_marker unchanged.
//
// libapriltag's estimate_tag_pose works in its own conventions:
// - pixels: its corners and homography put pixel centres at +0.5, so it is given the principal
//   point + 0.5 (the same camera in its pixels);
// - tag size: the side of the border square (for apriltag_36h11 the printed square;
//   border_side_m);
// - the tag frame: apriltag_pose.c pairs p[0..3] (the tag's BL, BR, TR, TL as printed) with
//   (-1, 1), (1, 1), (1, -1), (-1, -1) times size/2: x right and y down as printed, so z points
//   into the tag. Waymark's frame is it turned by 180 degrees about x (y and z flipped), with the
//   same origin: camera_from_marker = camera_from_tag * diag(1, -1, -1).
// The report's clean bucket checks both: a wrong frame shows as a 180-degree rotation error, a
// half-pixel error as a mean lateral offset of 0.5 px.

#include "pose_method.h"

#include <cstdlib>
#include <memory>

#include <apriltag/apriltag_pose.h>
#include <opencv2/calib3d.hpp>

#include <waymark/core/image_view.h>
#include <waymark/detect/marker_detector.h>
#include <waymark/markers/family.h>
#include <waymark/markers/marker_geometry.h>
#include <waymark/pose/marker_pose.h>

#include "apriltag_detector.h"
#include "marker_method.h"

namespace waymark::bench {
namespace {

// camera_from_marker by IPPE_SQUARE from the printed square's corners TL, TR, BR, BL.
Rigid3 ippe_square(const Camera& camera, const Quad& corners_px, double side_m) {
  const double h = side_m / 2;
  const std::vector<cv::Point3d> object = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
  std::vector<cv::Point2d> image;
  for (const Eigen::Vector2d& c : corners_px) image.emplace_back(c.x(), c.y());
  cv::Mat rvec, tvec;
  cv::solvePnP(object, image, camera.camera_matrix(), camera.distortion_coefficients(), rvec, tvec,
               false, cv::SOLVEPNP_IPPE_SQUARE);
  return Rigid3::from_rvec_tvec({rvec.at<double>(0), rvec.at<double>(1), rvec.at<double>(2)},
                                {tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2)});
}

// A corner detector of the shared wrappers, followed by IPPE_SQUARE.
PoseMethod ippe_on(const Method& detector, const std::string& name, const std::string& settings) {
  PoseMethod method;
  method.name = name;
  method.settings = settings;
  method.reads = detector.reads;
  method.make = [detector](const std::string& family, const Camera& camera, double side_m) {
    const DetectFn detect = detector.for_families({family});
    return PoseFn([detect, camera, side_m](const cv::Mat& gray) {
      std::vector<MarkerPoseEstimate> out;
      for (const Detection& d : detect(gray)) {
        out.push_back({d.id, ippe_square(camera, d.corners_px, side_m), false});
      }
      return out;
    });
  };
  return method;
}

// Debian's libapriltag 3.3 exports estimate_tag_pose but not matd_destroy; its matd_t is one
// calloc'd block (a flexible array member, common/matd.h), which matd_destroy frees as it is.
void free_matd(matd_t* m) { std::free(m); }

Rigid3 marker_from_apriltag_pose(const apriltag_pose_t& pose) {
  Eigen::Matrix4d camera_from_tag = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) camera_from_tag(r, c) = MATD_EL(pose.R, r, c);
    camera_from_tag(r, 3) = MATD_EL(pose.t, r, 0);
  }
  const Eigen::Matrix4d tag_from_marker = Eigen::Vector4d(1, -1, -1, 1).asDiagonal();
  return Rigid3::from_matrix4(camera_from_tag * tag_from_marker);
}

}  // namespace

PoseMethod waymark_pose_method() {
  PoseMethod method;
  method.name = "waymark";
  method.settings =
      "waymark::MarkerDetector (default options) + solve_marker_pose (default options), the best "
      "solution";
  method.reads = [](const std::string&) { return true; };
  method.make = [](const std::string& family, const Camera& camera, double side_m) {
    MarkerDetectorOptions options;
    options.families = {family};
    auto detector = std::make_shared<const MarkerDetector>(options);
    return PoseFn([detector, camera, side_m](const cv::Mat& gray) {
      std::vector<MarkerPoseEstimate> out;
      for (const MarkerDetection& d : detector->detect(view_of(gray))) {
        const MarkerPose pose = solve_marker_pose(camera, d.corners_px, side_m);
        out.push_back({d.id, pose.best.camera_from_marker, pose.ambiguous});
      }
      return out;
    });
  };
  return method;
}

PoseMethod apriltag_pose_method() {
  PoseMethod method;
  method.name = "apriltag";
  method.settings =
      "libapriltag 3.3 at its defaults (quad_decimate 2, nthreads 1) + its estimate_tag_pose, tag "
      "size = the border square, principal point + 0.5 px, tag frame turned 180 deg about x";
  method.reads = apriltag_reads;
  method.make = [](const std::string& family, const Camera& camera, double side_m) {
    auto detector = std::make_shared<const AprilTagDetector>(family, 2.0);
    const double tag_size_m = border_side_m(marker_family(family), side_m);
    return PoseFn([detector, camera, tag_size_m](const cv::Mat& gray) {
      std::vector<MarkerPoseEstimate> out;
      detector->for_each_detection(gray, [&](apriltag_detection_t& d) {
        apriltag_detection_info_t info{&d,
                                       tag_size_m,
                                       camera.fx_px(),
                                       camera.fy_px(),
                                       camera.cx_px() + 0.5,
                                       camera.cy_px() + 0.5};
        apriltag_pose_t pose{nullptr, nullptr};
        estimate_tag_pose(&info, &pose);
        out.push_back({d.id, marker_from_apriltag_pose(pose), false});
        free_matd(pose.R);
        free_matd(pose.t);
      });
      return out;
    });
  };
  return method;
}

PoseMethod apriltag_ippe_method() {
  return ippe_on(apriltag_method(2), "apriltag_ippe",
                 "libapriltag 3.3 at its defaults, its corners (converted, marker_method.h) + "
                 "cv::solvePnP SOLVEPNP_IPPE_SQUARE");
}

PoseMethod opencv_ippe_method(bool subpix) {
  return ippe_on(opencv_method(subpix), subpix ? "opencv_subpix_ippe" : "opencv_ippe",
                 std::string("cv::aruco::detectMarkers (DetectorParameters::create()") +
                     (subpix ? " with CORNER_REFINE_SUBPIX" : ", no corner refinement") +
                     ") + cv::solvePnP SOLVEPNP_IPPE_SQUARE on its corners");
}

std::vector<PoseMethod> single_marker_pose_methods() {
  return {waymark_pose_method(), apriltag_pose_method(), apriltag_ippe_method(),
          opencv_ippe_method(false), opencv_ippe_method(true)};
}

}  // namespace waymark::bench
