// AprilTag 3 (Debian libapriltag-dev 3.3), configured as its README and defaults say.
//
// Conventions, checked on rendered tags (bench/README.md, "Markers"): libapriltag puts pixel
// centres at +0.5 (the edge between columns 119 and 120 comes out at x = 120.0), so 0.5 is
// subtracted; its p[0..3] go counter-clockwise on screen from the tag's bottom-left: BL, BR, TR,
// TL of the tag as printed, so waymark's TL, TR, BR, BL are p[3], p[2], p[1], p[0]. Its quad is
// the border square (family.h), which for the reversed borders (tagStandard, tagCircle,
// tagCustom) lies inside the printed square (41h12: its central 5/9): printed_square_from_border
// maps it out.
//
// Corrected bits: 2, apriltag_detector_add_family's default, except for the families of more
// than 40 000 codes (tagCustom48h12, tagCircle49h12, tagStandard52h13): libapriltag 3.3's 2-bit
// table holds every code with every 1- and 2-bit error, 4.7 to 7.5 GB each, so its maintainers
// advise apriltag_detector_add_family_bits(..., 1) for them (AprilRobotics/apriltag#68, #343;
// apriltag_ros#73), 0.1 to 0.2 GB.

#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h10.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagCircle21h7.h>
#include <apriltag/tagCircle49h12.h>
#include <apriltag/tagCustom48h12.h>
#include <apriltag/tagStandard41h12.h>
#include <apriltag/tagStandard52h13.h>

#include "apriltag_detector.h"

namespace waymark::bench {
namespace {

struct FamilyFunctions {
  apriltag_family_t* (*create)();
  void (*destroy)(apriltag_family_t*);
  int bits_corrected = 2;
};

const std::map<std::string, FamilyFunctions>& apriltag_families() {
  static const std::map<std::string, FamilyFunctions> families = {
      {"apriltag_16h5", {tag16h5_create, tag16h5_destroy}},
      {"apriltag_25h9", {tag25h9_create, tag25h9_destroy}},
      {"apriltag_36h10", {tag36h10_create, tag36h10_destroy}},
      {"apriltag_36h11", {tag36h11_create, tag36h11_destroy}},
      {"apriltag_41h12", {tagStandard41h12_create, tagStandard41h12_destroy}},
      {"apriltag_52h13", {tagStandard52h13_create, tagStandard52h13_destroy, 1}},
      {"apriltag_circle21h7", {tagCircle21h7_create, tagCircle21h7_destroy}},
      {"apriltag_circle49h12", {tagCircle49h12_create, tagCircle49h12_destroy, 1}},
      {"apriltag_custom48h12", {tagCustom48h12_create, tagCustom48h12_destroy, 1}},
  };
  return families;
}

}  // namespace

bool apriltag_reads(const std::string& family) { return apriltag_families().count(family) > 0; }

AprilTagDetector::AprilTagDetector(const std::string& family, double quad_decimate)
    : name_(family) {
  const FamilyFunctions& functions = apriltag_families().at(family);
  destroy_family_ = functions.destroy;
  family_ = functions.create();
  detector_ = apriltag_detector_create();
  detector_->nthreads = 1;
  detector_->quad_decimate = static_cast<float>(quad_decimate);
  apriltag_detector_add_family_bits(detector_, family_, functions.bits_corrected);
}

AprilTagDetector::~AprilTagDetector() {
  apriltag_detector_destroy(detector_);
  destroy_family_(family_);
}

void AprilTagDetector::for_each_detection(
    const cv::Mat& gray, const std::function<void(apriltag_detection_t&)>& each) const {
  image_u8_t image{gray.cols, gray.rows, static_cast<int32_t>(gray.step[0]),
                   const_cast<std::uint8_t*>(gray.ptr<std::uint8_t>(0))};
  zarray_t* detections = apriltag_detector_detect(detector_, &image);
  for (int i = 0; i < zarray_size(detections); ++i) {
    apriltag_detection_t* d = nullptr;
    zarray_get(detections, i, &d);
    each(*d);
  }
  apriltag_detections_destroy(detections);
}

void AprilTagDetector::detect(const cv::Mat& gray, std::vector<Detection>& out) const {
  for_each_detection(gray, [&](const apriltag_detection_t& d) {
    out.push_back(
        {name_, d.id, printed_square_from_border(name_, border_from_apriltag_corners(d))});
  });
}

Quad border_from_apriltag_corners(const apriltag_detection_t& d) {
  std::array<Eigen::Vector2d, 4> p;
  for (int k = 0; k < 4; ++k) p[k] = Eigen::Vector2d(d.p[k][0], d.p[k][1]);
  return border_from_apriltag_corners(p);
}

Quad border_from_apriltag_corners(const std::array<Eigen::Vector2d, 4>& p) {
  const Eigen::Vector2d half_pixel(0.5, 0.5);
  return {p[3] - half_pixel, p[2] - half_pixel, p[1] - half_pixel, p[0] - half_pixel};
}

Method apriltag_method(double quad_decimate) {
  Method method;
  const std::string decimate = std::to_string(static_cast<int>(quad_decimate));
  method.name = "apriltag_d" + decimate;
  method.settings = "libapriltag 3.3, nthreads 1, quad_decimate " + decimate +
                    (quad_decimate == 2 ? " (its default)" : "") +
                    (quad_decimate == 1 ? " (full resolution)" : "") +
                    ", refine_edges 1, decode_sharpening 0.25 (defaults), 2 corrected bits (1 for "
                    "48h12, 49h12, 52h13, whose 2-bit tables take GBs), one detector per family";
  method.reads = apriltag_reads;
  method.for_families = [quad_decimate](const std::vector<std::string>& families) {
    std::vector<std::shared_ptr<const AprilTagDetector>> detectors;
    for (const std::string& family : families) {
      detectors.push_back(std::make_shared<const AprilTagDetector>(family, quad_decimate));
    }
    return DetectFn([detectors](const cv::Mat& gray) {
      std::vector<Detection> out;
      for (const auto& detector : detectors) detector->detect(gray, out);
      return out;
    });
  };
  return method;
}

}  // namespace waymark::bench
