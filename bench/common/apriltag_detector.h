#pragma once
// One libapriltag 3.3 detector for one family, as the marker wrappers configure it
// (apriltag_method.cc): nthreads 1, the given quad_decimate, 2 corrected bits (1 for the
// families of over 40 000 codes). Its raw detections are open to harnesses that need more than
// the corners (bench/pose runs libapriltag's own pose estimate on them).

#include <functional>
#include <string>
#include <vector>

#include <apriltag/apriltag.h>
#include <opencv2/core/mat.hpp>

#include "marker_method.h"

namespace waymark::bench {

// Whether libapriltag reads the family (family.h name).
bool apriltag_reads(const std::string& family);

class AprilTagDetector {
 public:
  // `family` must be one apriltag_reads accepts.
  AprilTagDetector(const std::string& family, double quad_decimate);
  ~AprilTagDetector();
  AprilTagDetector(const AprilTagDetector&) = delete;
  AprilTagDetector& operator=(const AprilTagDetector&) = delete;

  // Calls `each` with every detection of the CV_8UC1 frame, in libapriltag's own conventions,
  // before they are freed.
  void for_each_detection(const cv::Mat& gray,
                          const std::function<void(apriltag_detection_t&)>& each) const;
  // Appends every detection in waymark's convention (marker_method.h).
  void detect(const cv::Mat& gray, std::vector<Detection>& out) const;

 private:
  std::string name_;
  void (*destroy_family_)(apriltag_family_t*) = nullptr;
  apriltag_family_t* family_ = nullptr;
  apriltag_detector_t* detector_ = nullptr;
};

// border_from_apriltag_corners (marker_method.h) of a detection's p[0..3].
Quad border_from_apriltag_corners(const apriltag_detection_t& detection);

}  // namespace waymark::bench
