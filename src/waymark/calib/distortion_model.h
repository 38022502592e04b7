#pragma once
// Which of OpenCV's distortion coefficients a calibration estimates. Coefficients outside the
// model are held at zero.

#include <string>
#include <string_view>
#include <vector>

namespace waymark {

enum class DistortionModel {
  kK1K2,        // "k1k2": radial k1, k2 only; for narrow lenses or few views
  kK1K2P1P2K3,  // "k1k2p1p2k3": OpenCV's usual 5 coefficients (the default)
  kRational,    // "rational": k1..k6 with p1, p2 (OpenCV's CALIB_RATIONAL_MODEL), wide lenses
};

// Parses the command-line name ("k1k2", "k1k2p1p2k3", "rational"); throws InvalidArgument
// listing the names otherwise.
DistortionModel parse_distortion_model(std::string_view name);
std::string to_string(DistortionModel model);

// The cv::calibrateCamera flags that fit exactly this model's coefficients.
int opencv_calibration_flags(DistortionModel model);

// Names of the intrinsic parameters the model estimates, in OpenCV's order of
// stdDeviationsIntrinsics: fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6 (those not estimated are left
// out).
std::vector<std::string> estimated_parameter_names(DistortionModel model);

}  // namespace waymark
