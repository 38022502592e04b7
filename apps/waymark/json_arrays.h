#pragma once
// Vectors as JSON arrays, in the records every verb writes (x, y[, z[, w]] in order).

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace waymark::cli {

inline nlohmann::json to_array(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }
inline nlohmann::json to_array(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline nlohmann::json to_array(const Eigen::Vector4d& v) { return {v[0], v[1], v[2], v[3]}; }

}  // namespace waymark::cli
