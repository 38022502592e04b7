// Every code of every family checked against a library that defines the family, in the same run:
// the cells waymark prints (print_marker at one pixel per cell) against the cells the peer draws
// from its own tables, so a wrong code, bit order, layout or border fails here whatever the
// generator and the dictionaries JSON did.
//
//   OpenCV 4.6 aruco      DICT_4X4_50 .. DICT_7X7_1000 and DICT_ARUCO_ORIGINAL against aruco_*,
//                         drawn by Dictionary::drawMarker with a one-cell border.
//                         DICT_APRILTAG_16h5 .. 36h11 against apriltag_16h5 .. 36h11 turned by a
//                         half turn: OpenCV stores and draws them upside down (family.h).
//                         Its bytesList also holds each code after 90, 180 and 270 degree turns,
//                         decoded by OpenCV's getBitsFromByteList: they check
//                         MarkerFamily::rotate, on which reading a marker at any rotation rests.
//   libapriltag 3.3       its nine families against apriltag_*, drawn by apriltag_to_image (with
//                         the classic families' white ring, which waymark prints as quiet zone).
//
// No peer installed here has aruco_mip_36h12 (OpenCV added it in 4.7; libapriltag 3.3 has no
// ArUco family) or artag (only the ArUco 3.x library has it). For them family_test checks a few
// codes against values typed from the dictionaries JSON, and markers/generate_tables that their
// tables are what the JSON gives.

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <memory>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <string_view>

#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h10.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagCircle21h7.h>
#include <apriltag/tagCircle49h12.h>
#include <apriltag/tagCustom48h12.h>
#include <apriltag/tagStandard41h12.h>
#include <apriltag/tagStandard52h13.h>
#include <gtest/gtest.h>
#include <opencv2/aruco/dictionary.hpp>
#include <opencv2/core.hpp>

#include <waymark/markers/family.h>
#include <waymark/markers/marker_print.h>

namespace waymark {
namespace {

struct OpenCvPeer {
  std::string_view family;
  cv::aruco::PREDEFINED_DICTIONARY_NAME dictionary;
  bool half_turn;  // OpenCV's marker is ours turned by 180 degrees
};

const OpenCvPeer kOpenCvPeers[] = {
    {"aruco_4x4_50", cv::aruco::DICT_4X4_50, false},
    {"aruco_4x4_100", cv::aruco::DICT_4X4_100, false},
    {"aruco_4x4_250", cv::aruco::DICT_4X4_250, false},
    {"aruco_4x4_1000", cv::aruco::DICT_4X4_1000, false},
    {"aruco_5x5_50", cv::aruco::DICT_5X5_50, false},
    {"aruco_5x5_100", cv::aruco::DICT_5X5_100, false},
    {"aruco_5x5_250", cv::aruco::DICT_5X5_250, false},
    {"aruco_5x5_1000", cv::aruco::DICT_5X5_1000, false},
    {"aruco_6x6_50", cv::aruco::DICT_6X6_50, false},
    {"aruco_6x6_100", cv::aruco::DICT_6X6_100, false},
    {"aruco_6x6_250", cv::aruco::DICT_6X6_250, false},
    {"aruco_6x6_1000", cv::aruco::DICT_6X6_1000, false},
    {"aruco_7x7_50", cv::aruco::DICT_7X7_50, false},
    {"aruco_7x7_100", cv::aruco::DICT_7X7_100, false},
    {"aruco_7x7_250", cv::aruco::DICT_7X7_250, false},
    {"aruco_7x7_1000", cv::aruco::DICT_7X7_1000, false},
    {"aruco_original", cv::aruco::DICT_ARUCO_ORIGINAL, false},
    {"apriltag_16h5", cv::aruco::DICT_APRILTAG_16h5, true},
    {"apriltag_25h9", cv::aruco::DICT_APRILTAG_25h9, true},
    {"apriltag_36h10", cv::aruco::DICT_APRILTAG_36h10, true},
    {"apriltag_36h11", cv::aruco::DICT_APRILTAG_36h11, true},
};

struct AprilTagPeer {
  std::string_view family;
  apriltag_family_t* (*create)();
  void (*destroy)(apriltag_family_t*);
};

const AprilTagPeer kAprilTagPeers[] = {
    {"apriltag_16h5", tag16h5_create, tag16h5_destroy},
    {"apriltag_25h9", tag25h9_create, tag25h9_destroy},
    {"apriltag_36h10", tag36h10_create, tag36h10_destroy},
    {"apriltag_36h11", tag36h11_create, tag36h11_destroy},
    {"apriltag_41h12", tagStandard41h12_create, tagStandard41h12_destroy},
    {"apriltag_52h13", tagStandard52h13_create, tagStandard52h13_destroy},
    {"apriltag_circle21h7", tagCircle21h7_create, tagCircle21h7_destroy},
    {"apriltag_circle49h12", tagCircle49h12_create, tagCircle49h12_destroy},
    {"apriltag_custom48h12", tagCustom48h12_create, tagCustom48h12_destroy},
};

const std::string_view kWithoutPeer[] = {"aruco_mip_36h12", "artag"};

// Where two cell grids (CV_8UC1, 0 black, 255 white) first differ, or "" when they are equal.
std::string first_difference(const cv::Mat& ours, const cv::Mat& peers) {
  if (ours.size() != peers.size()) {
    std::ostringstream text;
    text << "grids of " << ours.size() << " (waymark) and " << peers.size() << " (peer) cells";
    return text.str();
  }
  for (int y = 0; y < ours.rows; ++y) {
    for (int x = 0; x < ours.cols; ++x) {
      if (ours.at<std::uint8_t>(y, x) != peers.at<std::uint8_t>(y, x)) {
        std::ostringstream text;
        text << "cell (" << x << ", " << y << ") is " << int{ours.at<std::uint8_t>(y, x)}
             << " in waymark's grid, " << int{peers.at<std::uint8_t>(y, x)} << " in the peer's";
        return text.str();
      }
    }
  }
  return "";
}

// Counts the ids whose grids differ and keeps the first, so a wrong layout reports once per
// family rather than once per id.
class Mismatches {
 public:
  explicit Mismatches(std::string_view family) : family_(family) {}
  void add(int id, const std::string& difference) {
    if (difference.empty()) return;
    if (count_++ == 0) first_ = "id " + std::to_string(id) + ": " + difference;
  }
  void expect_none() const {
    EXPECT_EQ(count_, 0) << family_ << ": " << count_ << " ids differ, first " << first_;
  }

 private:
  std::string_view family_;
  int count_ = 0;
  std::string first_;
};

cv::Mat printed_cells(const MarkerFamily& family, int id, int quiet_zone_cells) {
  return print_marker(family, id, 0.1, 1, quiet_zone_cells).gray;
}

TEST(FamilyPeerTables, EveryFamilyIsComparedOrHasNoPeer) {
  std::set<std::string_view> accounted(std::begin(kWithoutPeer), std::end(kWithoutPeer));
  for (const OpenCvPeer& peer : kOpenCvPeers) accounted.insert(peer.family);
  for (const AprilTagPeer& peer : kAprilTagPeers) accounted.insert(peer.family);
  const std::span<const std::string_view> names = marker_family_names();
  EXPECT_EQ(accounted, std::set<std::string_view>(names.begin(), names.end()));
}

TEST(FamilyPeerTables, CellsMatchOpenCvDrawMarker) {
  for (const OpenCvPeer& peer : kOpenCvPeers) {
    const MarkerFamily& family = marker_family(peer.family);
    const cv::Ptr<cv::aruco::Dictionary> dictionary =
        cv::aruco::getPredefinedDictionary(peer.dictionary);
    ASSERT_EQ(family.code_count(), dictionary->bytesList.rows) << peer.family;
    // OpenCV's one-cell black border is our printed square's border (classic AprilTags
    // included: their white ring is quiet zone), so the grids are compared without quiet zone.
    const int side_cells = dictionary->markerSize + 2;
    Mismatches mismatches(peer.family);
    for (int id = 0; id < family.code_count(); ++id) {
      cv::Mat drawn;
      dictionary->drawMarker(id, side_cells, drawn, 1);
      if (peer.half_turn) cv::rotate(drawn, drawn, cv::ROTATE_180);
      mismatches.add(id, first_difference(printed_cells(family, id, 0), drawn));
    }
    mismatches.expect_none();
  }
}

// The data cells of `code` as waymark lays them out, cropped to OpenCV's n x n bit grid (1 white,
// 0 black): every OpenCV family has a one-cell border around its data in our grid.
cv::Mat data_bits(const MarkerFamily& family, std::uint64_t code, int bits_per_side) {
  cv::Mat bits(bits_per_side, bits_per_side, CV_8UC1);
  for (int y = 0; y < bits_per_side; ++y) {
    for (int x = 0; x < bits_per_side; ++x) {
      bits.at<std::uint8_t>(y, x) = family.is_white(code, MarkerCell{x + 1, y + 1}) ? 1 : 0;
    }
  }
  return bits;
}

TEST(FamilyPeerTables, TurnsMatchOpenCvBytesList) {
  for (const OpenCvPeer& peer : kOpenCvPeers) {
    const MarkerFamily& family = marker_family(peer.family);
    const cv::Ptr<cv::aruco::Dictionary> dictionary =
        cv::aruco::getPredefinedDictionary(peer.dictionary);
    const int n = dictionary->markerSize;
    const int bytes_per_turn = (n * n + 7) / 8;
    Mismatches mismatches(peer.family);
    for (int id = 0; id < family.code_count(); ++id) {
      // bytesList row id holds the marker turned by 0, 1, 2, 3 quarter turns counter-clockwise,
      // one after the other (opencv2/aruco/dictionary.hpp).
      std::uint8_t* row = dictionary->bytesList.ptr<std::uint8_t>(id);
      for (int turn = 0; turn < 4; ++turn) {
        const cv::Mat turned_bytes(1, bytes_per_turn, CV_8UC1, row + turn * bytes_per_turn);
        const cv::Mat opencv_bits = cv::aruco::Dictionary::getBitsFromByteList(turned_bytes, n);
        const std::uint64_t ours = family.rotate(family.code(id), (peer.half_turn ? 2 : 0) + turn);
        const std::string difference = first_difference(data_bits(family, ours, n), opencv_bits);
        if (!difference.empty()) {
          mismatches.add(id, std::to_string(turn) + " quarter turns: " + difference);
          break;
        }
      }
    }
    mismatches.expect_none();
  }
}

TEST(FamilyPeerTables, CellsMatchLibapriltagToImage) {
  for (const AprilTagPeer& peer : kAprilTagPeers) {
    const MarkerFamily& family = marker_family(peer.family);
    const std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)> tags(peer.create(),
                                                                                peer.destroy);
    ASSERT_EQ(family.code_count(), static_cast<int>(tags->ncodes)) << peer.family;
    // apriltag_to_image draws the whole total_width grid; what lies outside our printed square is
    // the classic families' white ring, printed here as one cell of quiet zone.
    const int quiet_zone_cells = (tags->total_width - family.grid_cells()) / 2;
    Mismatches mismatches(peer.family);
    for (int id = 0; id < family.code_count(); ++id) {
      const std::unique_ptr<image_u8_t, void (*)(image_u8_t*)> image(
          apriltag_to_image(tags.get(), id), image_u8_destroy);
      const cv::Mat drawn(image->height, image->width, CV_8UC1, image->buf,
                          static_cast<std::size_t>(image->stride));
      mismatches.add(id, first_difference(printed_cells(family, id, quiet_zone_cells), drawn));
    }
    mismatches.expect_none();
  }
}

}  // namespace
}  // namespace waymark
