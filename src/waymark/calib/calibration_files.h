#pragma once
// The files a calibration run writes: the OpenCV FileStorage camera file (io/camera_file.h,
// with avg_reprojection_error and per_view_reprojection_errors as OpenCV's calibration sample
// writes them), optionally a ROS camera_info file, and the coverage picture beside the camera
// file. Every file is replaced atomically and the camera file is written last, so a run that
// fails at any point leaves an existing calibration file as it was.

#include <filesystem>
#include <optional>
#include <string>

#include <waymark/calib/calibrate_images.h>

namespace waymark {

struct CalibrationOutputs {
  std::filesystem::path camera_file;              // OpenCV FileStorage (.yml/.yaml, .xml or .json)
  std::optional<std::filesystem::path> ros_file;  // ROS camera_info YAML, when wanted
  std::string camera_name = "camera";             // the ROS file's camera_name
};

// The coverage picture's path: beside the camera file, "<stem>_coverage.png"
// (camera.yml -> camera_coverage.png).
std::filesystem::path coverage_image_path(const std::filesystem::path& camera_file);

// Throws IoError naming the path when a file could not be created there: its folder is missing
// or not writable, or the path is a folder. Calling it before a long detection run saves the
// user from losing the run to a typo in -o.
void check_output_writable(const std::filesystem::path& path);

// Writes the coverage picture, the ROS file (when asked) and then the camera file. Throws
// IoError naming the file that could not be written.
void write_calibration_files(const CalibrationOutputs& outputs,
                             const ImageCalibration& calibration);

// What `waymark calibrate` does: checks that the outputs can be written (before the long
// detection), calibrates from `source` (calibrate_images) and writes the files. Throws what
// those throw; any failure leaves existing output files untouched.
ImageCalibration calibrate_and_save(FrameSource& source, const CalibrationTarget& target,
                                    const ImageCalibrationOptions& options,
                                    const CalibrationOutputs& outputs,
                                    const DetectionProgressCallback& progress);

}  // namespace waymark
