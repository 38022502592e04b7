#include "annotation.h"

#include <cstdio>
#include <string_view>
#include <system_error>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/core/error.h>
#include <waymark/io/atomic_file.h>

namespace waymark::cli {
namespace {

// The n-th frame of the sequence `stem`.
std::string sequence_frame_name(const std::string& stem, long long n) {
  char number[24];
  std::snprintf(number, sizeof number, "_%04lld", n);
  return stem + number;
}

}  // namespace

std::string annotated_frame_name(const Frame& frame) {
  const std::string& source = frame.source;
  if (names_camera(source)) {
    return sequence_frame_name("camera" + source.substr(kCameraInputPrefix.size()), frame.index) +
           ".png";
  }
  // A frame of a sequence: "<path>#<frame number>" (frame_source.h).
  const std::size_t hash = source.rfind('#');
  if (hash != std::string::npos && hash + 1 < source.size() &&
      source.find_first_not_of("0123456789", hash + 1) == std::string::npos) {
    const std::string stem = std::filesystem::path(source.substr(0, hash)).stem().string();
    return sequence_frame_name(stem, std::stoll(source.substr(hash + 1))) + ".png";
  }
  return std::filesystem::path(source).stem().string() + ".png";
}

AnnotationFolder::AnnotationFolder(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  if (std::filesystem::exists(dir_, ec) && !std::filesystem::is_directory(dir_, ec)) {
    throw IoError("--annotate " + dir_.string() + " is a file, not a folder");
  }
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw IoError("cannot create the folder " + dir_.string() + ": " + ec.message());
}

void AnnotationFolder::write(const Frame& frame, const cv::Mat& canvas) {
  std::string name = annotated_frame_name(frame);
  if (!used_names_.insert(name).second) {
    const std::filesystem::path first(name);
    name = first.stem().string() + "-" + std::to_string(frame.index) + ".png";
    used_names_.insert(name);
  }
  const std::filesystem::path path = dir_ / name;
  std::error_code ec;
  if (std::filesystem::equivalent(path, frame.source, ec)) {
    throw IoError("--annotate " + dir_.string() + " would overwrite the input " + frame.source +
                  " with its annotated frame; give another folder");
  }
  write_file_atomically(path, [&](const std::filesystem::path& temporary) {
    if (!cv::imwrite(temporary.string(), canvas)) {
      throw IoError("cannot write the annotated frame " + path.string());
    }
  });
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

}  // namespace waymark::cli
