#pragma once
// --annotate: the folder of annotated frames that detect and pose write, shared by every target
// kind so the folder checks, file names and atomic writes are the same.

#include <filesystem>
#include <set>
#include <string>

#include <opencv2/core/mat.hpp>

#include <waymark/io/frame_source.h>

namespace waymark::cli {

// The file name (without folder) an annotated frame takes after its source: an image file keeps
// its stem (photos/left01.jpg -> left01.png); a frame of a video or another sequence is named
// <stem>_<frame number, at least 4 digits> (drive.mp4#17 -> drive_0017.png), as `waymark render`
// names the frames it writes (frame_0000.png ...); a camera's frame gets its index
// (camera:0 -> camera0_0017.png).
std::string annotated_frame_name(const Frame& frame);

// The folder, created if needed. Each frame is written atomically under
// annotated_frame_name(); a name met twice in one run (a/x.jpg and b/x.png) gets the frame's
// index appended to the later one (x-1.png), so no annotated frame replaces another.
class AnnotationFolder {
 public:
  // Throws IoError if `dir` is a file or cannot be created.
  explicit AnnotationFolder(std::filesystem::path dir);

  // Throws IoError if the file cannot be written, or if it would be the frame's own source (an
  // input image annotated into its own folder), which is never overwritten.
  void write(const Frame& frame, const cv::Mat& canvas);

 private:
  std::filesystem::path dir_;
  std::set<std::string> used_names_;
};

// The frame in colour, to draw on.
cv::Mat annotation_canvas(const Frame& frame);

}  // namespace waymark::cli
