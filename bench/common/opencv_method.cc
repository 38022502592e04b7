// OpenCV 4.6's aruco module (opencv_contrib), at its default parameters and with sub-pixel
// corner refinement.
//
// Conventions, checked on rendered markers (bench/README.md, "Markers"): OpenCV puts pixel
// centres at integers, as waymark does. For its ArUco dictionaries its corners are the marker's
// TL, TR, BR, BL as printed, as waymark's. Its DICT_APRILTAG_* store every tag turned by 180
// degrees (markers/family.h), so on a tag printed by AprilTag (and waymark) the corner OpenCV
// calls top-left is the tag's bottom-right: waymark's TL, TR, BR, BL are OpenCV's 2, 3, 0, 1.

#include <map>
#include <string>

#include <opencv2/aruco.hpp>

#include "marker_method.h"

namespace waymark::bench {
namespace {

struct Dictionary {
  cv::aruco::PREDEFINED_DICTIONARY_NAME name;
  bool turned = false;  // stored turned by 180 degrees (OpenCV's AprilTag dictionaries)
};

const std::map<std::string, Dictionary>& opencv_dictionaries() {
  using namespace cv::aruco;
  static const std::map<std::string, Dictionary> dictionaries = {
      {"aruco_4x4_50", {DICT_4X4_50}},
      {"aruco_4x4_100", {DICT_4X4_100}},
      {"aruco_4x4_250", {DICT_4X4_250}},
      {"aruco_4x4_1000", {DICT_4X4_1000}},
      {"aruco_5x5_50", {DICT_5X5_50}},
      {"aruco_5x5_100", {DICT_5X5_100}},
      {"aruco_5x5_250", {DICT_5X5_250}},
      {"aruco_5x5_1000", {DICT_5X5_1000}},
      {"aruco_6x6_50", {DICT_6X6_50}},
      {"aruco_6x6_100", {DICT_6X6_100}},
      {"aruco_6x6_250", {DICT_6X6_250}},
      {"aruco_6x6_1000", {DICT_6X6_1000}},
      {"aruco_7x7_50", {DICT_7X7_50}},
      {"aruco_7x7_100", {DICT_7X7_100}},
      {"aruco_7x7_250", {DICT_7X7_250}},
      {"aruco_7x7_1000", {DICT_7X7_1000}},
      {"aruco_original", {DICT_ARUCO_ORIGINAL}},
      {"apriltag_16h5", {DICT_APRILTAG_16h5, true}},
      {"apriltag_25h9", {DICT_APRILTAG_25h9, true}},
      {"apriltag_36h10", {DICT_APRILTAG_36h10, true}},
      {"apriltag_36h11", {DICT_APRILTAG_36h11, true}},
  };
  return dictionaries;
}

struct FamilyPass {
  std::string family;
  cv::Ptr<cv::aruco::Dictionary> dictionary;
  bool turned = false;
};

}  // namespace

Method opencv_method(bool subpix) {
  Method method;
  method.name = subpix ? "opencv_subpix" : "opencv";
  method.settings = std::string("cv::aruco::detectMarkers, DetectorParameters::create()") +
                    (subpix ? " with cornerRefinementMethod = CORNER_REFINE_SUBPIX"
                            : " (defaults: no corner refinement)") +
                    ", one call per family";
  method.reads = [](const std::string& family) { return opencv_dictionaries().count(family) > 0; };
  method.for_families = [subpix](const std::vector<std::string>& families) {
    std::vector<FamilyPass> passes;
    for (const std::string& family : families) {
      const auto it = opencv_dictionaries().find(family);
      passes.push_back(
          {family, cv::aruco::getPredefinedDictionary(it->second.name), it->second.turned});
    }
    cv::Ptr<cv::aruco::DetectorParameters> parameters = cv::aruco::DetectorParameters::create();
    if (subpix) parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    return DetectFn([passes, parameters](const cv::Mat& gray) {
      std::vector<Detection> out;
      for (const FamilyPass& pass : passes) {
        std::vector<std::vector<cv::Point2f>> corners;
        std::vector<int> ids;
        cv::aruco::detectMarkers(gray, pass.dictionary, corners, ids, parameters);
        for (std::size_t i = 0; i < ids.size(); ++i) {
          Detection d{pass.family, ids[i], {}};
          for (int k = 0; k < 4; ++k) {
            const cv::Point2f& p = corners[i][pass.turned ? (k + 2) % 4 : k];
            d.corners_px[k] = Eigen::Vector2d(p.x, p.y);
          }
          out.push_back(std::move(d));
        }
      }
      return out;
    });
  };
  return method;
}

}  // namespace waymark::bench
