#include "charuco_photos.h"

#include <numeric>
#include <utility>

#include <opencv2/imgcodecs.hpp>

#include <waymark/core/error.h>

namespace waymark::bench {
namespace {

std::vector<MarkerPhoto> loaded(std::vector<MarkerPhoto> photos) {
  static constexpr const char* kDir = "/usr/share/doc/opencv-doc/opencv4/html/";
  for (MarkerPhoto& photo : photos) {
    const std::string path = std::string(kDir) + photo.name;
    photo.gray = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (photo.gray.empty()) {
      throw IoError("cannot read the photo " + path + "; install opencv-doc with scripts/setup.sh");
    }
  }
  return photos;
}

std::vector<MarkerPhoto> board_photo_list() {
  std::vector<int> board_ids(17);  // a 5x7 board: 17 white squares
  std::iota(board_ids.begin(), board_ids.end(), 0);
  // The drawings, as the photos show them (bench/README.md): every detected marker outlined in
  // green with a red mark on its first corner; chaxis and chcorners also a blue square and an
  // "id=N" label at every ChArUco corner OpenCV found, chaxis the board's axes from its top-left.
  const std::string outlines = "marker outlines and first-corner marks";
  const std::string corner_marks = outlines + ", a mark and an id label at every corner";
  return {
      {"choriginal.jpg", {}, "aruco_6x6_250", board_ids, ""},
      {"chocclusion.jpg", {}, "aruco_6x6_250", board_ids, corner_marks + "; a mouse over a third"},
      {"chaxis.jpg", {}, "aruco_6x6_250", board_ids, corner_marks + ", the board's axes"},
      {"chcorners.jpg", {}, "aruco_6x6_250", board_ids, corner_marks},
  };
}

}  // namespace

std::vector<MarkerPhoto> charuco_board_photos() { return loaded(board_photo_list()); }

std::vector<MarkerPhoto> charuco_photos() {
  std::vector<MarkerPhoto> photos = board_photo_list();
  // The ids as printed, read off the photo by OpenCV and waymark alike.
  photos.push_back(
      {"singlemarkersoriginal.jpg", {}, "aruco_6x6_250", {23, 40, 62, 98, 124, 203}, ""});
  return loaded(std::move(photos));
}

}  // namespace waymark::bench
