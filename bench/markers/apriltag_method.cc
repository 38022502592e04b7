// AprilTag 3 (Debian libapriltag-dev 3.3), configured as its README and defaults say.
//
// Conventions, checked on rendered tags (bench/README.md, "Markers"): libapriltag puts pixel
// centres at +0.5 (the edge between columns 119 and 120 comes out at x = 120.0), so 0.5 is
// subtracted; its p[0..3] go counter-clockwise on screen from the tag's bottom-left: BL, BR, TR,
// TL of the tag as printed, so waymark's TL, TR, BR, BL are p[3], p[2], p[1], p[0]. Its quad is
// the border square (family.h), which for tagStandard41h12 is the central 5/9 of the printed
// square: printed_square_from_border maps it out.

#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h10.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagStandard41h12.h>
#include <apriltag/tagStandard52h13.h>

#include "method.h"

namespace waymark::bench {
namespace {

struct FamilyFunctions {
  apriltag_family_t* (*create)();
  void (*destroy)(apriltag_family_t*);
};

const std::map<std::string, FamilyFunctions>& apriltag_families() {
  static const std::map<std::string, FamilyFunctions> families = {
      {"apriltag_16h5", {tag16h5_create, tag16h5_destroy}},
      {"apriltag_25h9", {tag25h9_create, tag25h9_destroy}},
      {"apriltag_36h10", {tag36h10_create, tag36h10_destroy}},
      {"apriltag_36h11", {tag36h11_create, tag36h11_destroy}},
      {"apriltag_41h12", {tagStandard41h12_create, tagStandard41h12_destroy}},
      {"apriltag_52h13", {tagStandard52h13_create, tagStandard52h13_destroy}},
  };
  return families;
}

// One libapriltag detector for one family; the peer's own way to read several families would
// be one detector with all of them, but the harness measures one pass per family (summed) for
// every peer alike.
class AprilTagDetector {
 public:
  AprilTagDetector(const std::string& family, double quad_decimate)
      : name_(family), functions_(apriltag_families().at(family)) {
    family_ = functions_.create();
    detector_ = apriltag_detector_create();
    detector_->nthreads = 1;
    detector_->quad_decimate = static_cast<float>(quad_decimate);
    apriltag_detector_add_family(detector_, family_);
  }
  ~AprilTagDetector() {
    apriltag_detector_destroy(detector_);
    functions_.destroy(family_);
  }
  AprilTagDetector(const AprilTagDetector&) = delete;
  AprilTagDetector& operator=(const AprilTagDetector&) = delete;

  void detect(const cv::Mat& gray, std::vector<Detection>& out) const {
    image_u8_t image{gray.cols, gray.rows, static_cast<int32_t>(gray.step[0]),
                     const_cast<std::uint8_t*>(gray.ptr<std::uint8_t>(0))};
    zarray_t* detections = apriltag_detector_detect(detector_, &image);
    for (int i = 0; i < zarray_size(detections); ++i) {
      apriltag_detection_t* d = nullptr;
      zarray_get(detections, i, &d);
      Quad border;
      for (int k = 0; k < 4; ++k) {
        const int p = 3 - k;  // TL, TR, BR, BL = p[3], p[2], p[1], p[0]
        border[k] = Eigen::Vector2d(d->p[p][0] - 0.5, d->p[p][1] - 0.5);
      }
      out.push_back({name_, d->id, printed_square_from_border(name_, border)});
    }
    apriltag_detections_destroy(detections);
  }

 private:
  std::string name_;
  FamilyFunctions functions_;
  apriltag_family_t* family_ = nullptr;
  apriltag_detector_t* detector_ = nullptr;
};

}  // namespace

Method apriltag_method(double quad_decimate) {
  Method method;
  const std::string decimate = std::to_string(static_cast<int>(quad_decimate));
  method.name = "apriltag_d" + decimate;
  method.settings = "libapriltag 3.3, nthreads 1, quad_decimate " + decimate +
                    (quad_decimate == 2 ? " (its default)" : "") +
                    (quad_decimate == 1 ? " (full resolution)" : "") +
                    ", refine_edges 1, decode_sharpening 0.25 (defaults), 2 corrected bits, one "
                    "detector per family";
  method.reads = [](const std::string& family) { return apriltag_families().count(family) > 0; };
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
