#pragma once
// The error a calibration reports when the views it was given cannot make a calibration: too
// few views, no board found, images of different sizes, a degenerate set of poses.

#include <waymark/core/error.h>

namespace waymark {

// The input was read but is not enough (or not consistent enough) to calibrate from; the
// message says what was missing and what to do (take more views, check the target spec).
class CalibrationError : public Error {
 public:
  using Error::Error;
};

}  // namespace waymark
