#pragma once
// Real photos of printed ArUco markers shipped by Debian's opencv-doc (OpenCV's ChArUco and
// marker-detection tutorials): phone photos at 640x480 with soft focus, sharpening halos and
// JPEG, markers of about 3 px per cell. They have no corner truth, only which markers can be
// there: bench/markers scores them by ids (bench/README.md, "charuco_photos"), bench/boards
// compares ChArUco corners on the board photos (bench/README.md, "ChArUco corners on OpenCV's
// tutorial photos").

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace waymark::bench {

struct MarkerPhoto {
  std::string name;      // file name, e.g. "choriginal.jpg"
  cv::Mat gray;          // CV_8UC1, as shipped (640x480)
  std::string family;    // the family of every marker printed there
  std::vector<int> ids;  // the ids printed there (some may be hidden or drawn over)
  // What OpenCV's tutorial drew over the photo, empty for none: drawn outlines and corner marks
  // sit on the very edges and corners measured, so corners there are not measurements of the print.
  std::string drawn_over;
};

// choriginal, chocclusion, chaxis, chcorners: the same printed board (OpenCV's tutorial board,
// cv::aruco::CharucoBoard::create(5, 7, 0.04, 0.02, DICT_6X6_250): 5x7 squares, the marker half
// the square, ids 0..16), the last three with the tutorial's drawings over it. Throws IoError
// naming the file when one cannot be read.
std::vector<MarkerPhoto> charuco_board_photos();

// The board photos and singlemarkersoriginal (six aruco_6x6_250 markers on a sheet). Throws
// IoError naming the file when one cannot be read.
std::vector<MarkerPhoto> charuco_photos();

}  // namespace waymark::bench
