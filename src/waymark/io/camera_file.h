#pragma once
// Camera intrinsics files: OpenCV FileStorage (what OpenCV's calibration tools write) and ROS
// camera_info YAML (what ROS camera_calibration writes). Both store the pinhole matrix K, the
// distortion coefficients in OpenCV's order and the image size the calibration was made at.
//
// OpenCV FileStorage, YAML (first line `%YAML:1.0`), XML (ending with `</opencv_storage>`, as
// OpenCV writes it) or JSON, with the keys
//   image_width, image_height           integers, pixels
//   camera_matrix                       3x3 !!opencv-matrix [fx 0 cx; 0 fy cy; 0 0 1]
//   distortion_coefficients             1xN or Nx1 !!opencv-matrix, N = 4, 5, 8, 12 or 14
//                                       (k1 k2 p1 p2 [k3 [k4 k5 k6 [s1..s4 [tauX tauY]]]];
//                                       thin-prism and tilt terms must be zero)
// and any other keys, which are ignored (OpenCV's sample also writes nframes, flags,
// extrinsic_parameters, ...).
//
// ROS camera_info YAML, with the keys
//   image_width, image_height           integers, pixels
//   camera_name                         string (optional when loading)
//   camera_matrix                       {rows: 3, cols: 3, data: [9 numbers]}
//   distortion_model                    plumb_bob (5 coefficients k1 k2 p1 p2 k3) or
//                                       rational_polynomial (8: k1 k2 p1 p2 k3 k4 k5 k6)
//   distortion_coefficients             {rows: 1, cols: N, data: [N numbers]}
//   rectification_matrix                {rows: 3, cols: 3, ...} (optional; shape checked)
//   projection_matrix                   {rows: 3, cols: 4, ...} (optional; shape checked)
// K and D describe the raw (unrectified) image, which is what waymark works on; the
// rectification and projection matrices only matter to stereo rectification and are not used.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <waymark/core/camera.h>

namespace waymark {

// Reads a camera file in either format. The format is recognised from the content, not the
// name: a file starting with `%YAML:`, `<` or `{` is OpenCV FileStorage (YAML, XML, JSON),
// anything else is read as ROS camera_info YAML.
// Throws IoError when the file is missing or unreadable, FormatError naming the file and the
// key when a key is missing or has the wrong type or matrix shape, when the distortion model is
// not supported (fisheye "equidistant" is not, yet) or when the values are not a valid camera
// (e.g. fx <= 0).
Camera load_camera(const std::filesystem::path& path);

// What a calibration knows beside the intrinsics; written by save_camera_opencv under the keys
// OpenCV's calibration sample uses. Every field is optional: leave it empty to omit the key.
struct CameraFileExtras {
  // RMS reprojection error over all views, pixels. Key `avg_reprojection_error`.
  std::optional<double> avg_reprojection_error_px;
  // RMS reprojection error of each view, pixels, in the views' order. Key
  // `per_view_reprojection_errors` (Nx1 matrix).
  std::vector<double> per_view_reprojection_errors_px;

  // Throws InvalidArgument for a negative or non-finite error.
  void validate() const;
};

// Writes OpenCV FileStorage; the format follows the extension (.xml XML, .json JSON, anything
// else YAML), so OpenCV's own tools read the file. Keys: image_width, image_height,
// camera_matrix (3x3), distortion_coefficients (5x1, or 8x1 when k4..k6 are used), then the
// extras that are set. The file is replaced atomically (write_file_atomically). Throws IoError
// when it cannot be written, InvalidArgument for invalid extras.
void save_camera_opencv(const std::filesystem::path& path, const Camera& camera,
                        const CameraFileExtras& extras = {});

// Writes ROS camera_info YAML, atomically. The distortion model is plumb_bob, or
// rational_polynomial when k4..k6 are used; the rectification is the identity and the
// projection matrix is [K | 0], as for a monocular camera whose raw image is used as is.
// Throws IoError when the file cannot be written.
void save_camera_ros(const std::filesystem::path& path, const Camera& camera,
                     const std::string& camera_name);

}  // namespace waymark
