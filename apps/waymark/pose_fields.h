#pragma once
// The pose fields that the marker and map records share, as JSON and as CSV columns and cells in
// one order: a camera_from_X transform's rvec, tvec_m and quaternion, and the pose's standard
// deviations with the corner noise they assume.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <waymark/core/rigid3.h>
#include <waymark/io/result_writer.h>
#include <waymark/pose/pose_covariance.h>

#include "json_arrays.h"

namespace waymark::cli {

inline const std::vector<std::string>& transform_columns() {
  static const std::vector<std::string> names = {
      "rvec_x",   "rvec_y",       "rvec_z",       "tvec_x_m",     "tvec_y_m",
      "tvec_z_m", "quaternion_w", "quaternion_x", "quaternion_y", "quaternion_z"};
  return names;
}

inline const std::vector<std::string>& sigma_columns() {
  static const std::vector<std::string> names = {
      "sigma_x_mm",  "sigma_y_mm",  "sigma_z_mm",  "sigma_along_ray_mm",
      "sigma_x_deg", "sigma_y_deg", "sigma_z_deg", "corner_sigma_px"};
  return names;
}

inline void append_columns(std::vector<std::string>& header,
                           const std::vector<std::string>& columns) {
  header.insert(header.end(), columns.begin(), columns.end());
}

inline void add_transform(nlohmann::json& out, const Rigid3& transform) {
  out["rvec"] = to_array(transform.rvec());
  out["tvec_m"] = to_array(transform.translation_m());
  out["quaternion_wxyz"] = to_array(transform.quaternion_wxyz());
}

inline void add_sigma(nlohmann::json& out, const PoseSigma& sigma, double corner_sigma_px) {
  out["sigma_mm"] = to_array(sigma.translation_mm);
  out["sigma_along_ray_mm"] = sigma.along_ray_mm;
  out["sigma_deg"] = to_array(sigma.rotation_deg);
  out["corner_sigma_px"] = corner_sigma_px;
}

template <typename Values>
void append_numbers(std::vector<std::string>& cells, const Values& values) {
  for (double v : values) cells.push_back(csv_number(v));
}

// The cells of transform_columns(), in its order.
inline void append_transform_cells(std::vector<std::string>& cells, const Rigid3& transform) {
  append_numbers(cells, transform.rvec());
  append_numbers(cells, transform.translation_m());
  append_numbers(cells, transform.quaternion_wxyz());
}

// The cells of sigma_columns(), in its order.
inline void append_sigma_cells(std::vector<std::string>& cells, const PoseSigma& sigma,
                               double corner_sigma_px) {
  append_numbers(cells, sigma.translation_mm);
  cells.push_back(csv_number(sigma.along_ray_mm));
  append_numbers(cells, sigma.rotation_deg);
  cells.push_back(csv_number(corner_sigma_px));
}

}  // namespace waymark::cli
