// Finds the markers of one family in images, videos or a camera and prints each marker's id and
// corners, one line per marker:
//   detect_markers FAMILY INPUT...
//   detect_markers aruco_6x6_250 /usr/share/doc/opencv-doc/opencv4/html/charucoboard.jpg
// prints lines such as ".../charucoboard.jpg aruco_6x6_250 id 7 corners (x,y) (x,y) (x,y) (x,y)":
// the printed square's corners top-left, top-right, bottom-right, bottom-left as printed, in
// pixels. Exit code 0, 1 when something failed (a message says what), 2 for bad usage.

#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <waymark/waymark.h>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: " << argv[0] << " FAMILY INPUT...\n";
    return 2;
  }
  try {
    waymark::MarkerDetectorOptions options;
    options.families = {argv[1]};
    // Building the detector indexes the family's codes: build it once, use it for every frame.
    const waymark::MarkerDetector detector(options);
    const auto frames = waymark::open_frame_source(std::vector<std::string>(argv + 2, argv + argc));
    int exit_code = 0;
    while (const std::optional<waymark::Frame> frame = frames->next()) {
      if (!frame->error.empty()) {  // an unreadable image: say so and go on with the others
        std::cerr << "error: " << frame->error << "\n";
        exit_code = 1;
        continue;
      }
      for (const waymark::MarkerDetection& marker :
           detector.detect(waymark::view_of(frame->gray))) {
        std::cout << frame->source << " " << marker.family->name() << " id " << marker.id
                  << " corners";
        for (const Eigen::Vector2d& corner : marker.corners_px) {
          std::cout << " (" << corner.x() << "," << corner.y() << ")";
        }
        std::cout << "\n";
      }
    }
    return exit_code;
  } catch (const std::exception& e) {  // waymark::Error: bad family, missing file, ...
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
