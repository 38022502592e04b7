#include <waymark/calib/distortion_model.h>

#include <opencv2/calib3d.hpp>

#include <waymark/core/error.h>

namespace waymark {

DistortionModel parse_distortion_model(std::string_view name) {
  if (name == "k1k2") return DistortionModel::kK1K2;
  if (name == "k1k2p1p2k3") return DistortionModel::kK1K2P1P2K3;
  if (name == "rational") return DistortionModel::kRational;
  throw InvalidArgument("unknown distortion model '" + std::string(name) +
                        "': use k1k2, k1k2p1p2k3 (default) or rational (k1..k6, p1, p2)");
}

std::string to_string(DistortionModel model) {
  switch (model) {
    case DistortionModel::kK1K2:
      return "k1k2";
    case DistortionModel::kK1K2P1P2K3:
      return "k1k2p1p2k3";
    case DistortionModel::kRational:
      return "rational";
  }
  return "unknown";
}

int opencv_calibration_flags(DistortionModel model) {
  switch (model) {
    case DistortionModel::kK1K2:
      return cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_FIX_K3;
    case DistortionModel::kK1K2P1P2K3:
      return 0;
    case DistortionModel::kRational:
      return cv::CALIB_RATIONAL_MODEL;
  }
  return 0;
}

std::vector<std::string> estimated_parameter_names(DistortionModel model) {
  switch (model) {
    case DistortionModel::kK1K2:
      return {"fx", "fy", "cx", "cy", "k1", "k2"};
    case DistortionModel::kK1K2P1P2K3:
      return {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3"};
    case DistortionModel::kRational:
      return {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6"};
  }
  return {};
}

}  // namespace waymark
