#pragma once
// Real photos of printed ArUco markers shipped by Debian's opencv-doc (OpenCV's ChArUco and
// marker-detection tutorials): phone photos at 640x480 with soft focus, sharpening halos and
// JPEG, markers of about 3 px per cell. They have no corner truth, only which markers can be
// there, so they are scored by ids (bench/README.md, "charuco_photos").

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace waymark::bench {

struct MarkerPhoto {
  std::string name;      // file name, e.g. "choriginal.jpg"
  cv::Mat gray;          // CV_8UC1, as shipped (640x480)
  std::string family;    // the family of every marker printed there
  std::vector<int> ids;  // the ids printed there (some may be hidden or drawn over)
};

// choriginal, chocclusion, chaxis, chcorners (the tutorial's 5x7 ChArUco board of
// aruco_6x6_250, ids 0..16; the last three carry OpenCV's drawings over the board) and
// singlemarkersoriginal (six aruco_6x6_250 markers on a sheet). Throws IoError naming the file
// when one cannot be read.
std::vector<MarkerPhoto> charuco_photos();

}  // namespace waymark::bench
