#include <waymark/calib/calibration_files.h>

#include <system_error>

#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include <waymark/core/error.h>
#include <waymark/io/atomic_file.h>
#include <waymark/io/camera_file.h>

namespace waymark {

std::filesystem::path coverage_image_path(const std::filesystem::path& camera_file) {
  return camera_file.parent_path() / (camera_file.stem().string() + "_coverage.png");
}

void check_output_writable(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw IoError("cannot write '" + path.string() + "': it is a folder; give a file name");
  }
  const std::filesystem::path folder = path.parent_path().empty() ? "." : path.parent_path();
  if (!std::filesystem::is_directory(folder, error)) {
    throw IoError("cannot write '" + path.string() + "': the folder '" + folder.string() +
                  "' does not exist; create it first");
  }
  if (::access(folder.c_str(), W_OK) != 0) {
    throw IoError("cannot write '" + path.string() + "': the folder '" + folder.string() +
                  "' is not writable");
  }
}

void write_calibration_files(const CalibrationOutputs& outputs,
                             const ImageCalibration& calibration) {
  check_output_writable(outputs.camera_file);
  if (outputs.ros_file) check_output_writable(*outputs.ros_file);

  std::vector<CalibrationView> kept;
  for (const ViewFit& view : calibration.calibration.fit.views) {
    kept.push_back(calibration.detected.views[view.view_index]);
  }
  const cv::Mat picture = calibration.coverage.draw(kept);
  const std::filesystem::path picture_path = coverage_image_path(outputs.camera_file);
  write_file_atomically(picture_path, [&](const std::filesystem::path& temporary) {
    if (!cv::imwrite(temporary.string(), picture)) {
      throw IoError("could not write the coverage picture '" + picture_path.string() + "'");
    }
  });

  const CameraFit& fit = calibration.calibration.fit;
  if (outputs.ros_file) save_camera_ros(*outputs.ros_file, fit.camera, outputs.camera_name);

  CameraFileExtras extras;
  extras.avg_reprojection_error_px = fit.rms_px;
  for (const ViewFit& view : fit.views)
    extras.per_view_reprojection_errors_px.push_back(view.rms_px);
  save_camera_opencv(outputs.camera_file, fit.camera, extras);
}

ImageCalibration calibrate_and_save(FrameSource& source, const CalibrationTarget& target,
                                    const ImageCalibrationOptions& options,
                                    const CalibrationOutputs& outputs,
                                    const DetectionProgressCallback& progress) {
  check_output_writable(outputs.camera_file);
  if (outputs.ros_file) check_output_writable(*outputs.ros_file);
  ImageCalibration calibration = calibrate_images(source, target, options, progress);
  write_calibration_files(outputs, calibration);
  return calibration;
}

}  // namespace waymark
