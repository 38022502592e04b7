#pragma once
// --annotate: the folder of annotated frames that detect and pose write, shared by every target
// kind so the folder checks, file names and atomic writes are the same.

#include <filesystem>

#include <opencv2/core/mat.hpp>

#include <waymark/io/frame_source.h>

namespace waymark::cli {

// Creates the folder if needed; throws IoError if it is a file or cannot be created.
void prepare_annotate_dir(const std::filesystem::path& dir);

// The frame in colour, to draw on.
cv::Mat annotation_canvas(const Frame& frame);

// Writes `canvas` as dir/frame_NNNNNN.png (the frame's index), atomically.
void write_annotated_frame(const std::filesystem::path& dir, const Frame& frame,
                           const cv::Mat& canvas);

}  // namespace waymark::cli
