#include "charuco_photos.h"

#include <numeric>

#include <opencv2/imgcodecs.hpp>

#include <waymark/core/error.h>

namespace waymark::bench {

std::vector<MarkerPhoto> charuco_photos() {
  static constexpr const char* kDir = "/usr/share/doc/opencv-doc/opencv4/html/";
  std::vector<int> board_ids(17);  // a 5x7 board: 17 white squares
  std::iota(board_ids.begin(), board_ids.end(), 0);
  std::vector<MarkerPhoto> photos = {
      {"choriginal.jpg", {}, "aruco_6x6_250", board_ids},
      {"chocclusion.jpg", {}, "aruco_6x6_250", board_ids},
      {"chaxis.jpg", {}, "aruco_6x6_250", board_ids},
      {"chcorners.jpg", {}, "aruco_6x6_250", board_ids},
      // The ids as printed, read off the photo by OpenCV and waymark alike.
      {"singlemarkersoriginal.jpg", {}, "aruco_6x6_250", {23, 40, 62, 98, 124, 203}},
  };
  for (MarkerPhoto& photo : photos) {
    const std::string path = std::string(kDir) + photo.name;
    photo.gray = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (photo.gray.empty()) {
      throw IoError("cannot read the photo " + path + "; install opencv-doc with scripts/setup.sh");
    }
  }
  return photos;
}

}  // namespace waymark::bench
