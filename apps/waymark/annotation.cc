#include "annotation.h"

#include <cstdio>
#include <system_error>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/core/error.h>
#include <waymark/io/atomic_file.h>

namespace waymark::cli {

void prepare_annotate_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec)) {
    throw IoError("--annotate " + dir.string() + " is a file, not a folder");
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError("cannot create the folder " + dir.string() + ": " + ec.message());
}

cv::Mat annotation_canvas(const Frame& frame) {
  cv::Mat canvas;
  if (frame.image.channels() == 3) {
    canvas = frame.image.clone();
  } else {
    cv::cvtColor(frame.gray, canvas, cv::COLOR_GRAY2BGR);
  }
  return canvas;
}

void write_annotated_frame(const std::filesystem::path& dir, const Frame& frame,
                           const cv::Mat& canvas) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d.png", frame.index);
  write_file_atomically(dir / name, [&](const std::filesystem::path& temporary) {
    if (!cv::imwrite(temporary.string(), canvas)) {
      throw IoError("cannot write the annotated frame " + (dir / name).string());
    }
  });
}

}  // namespace waymark::cli
