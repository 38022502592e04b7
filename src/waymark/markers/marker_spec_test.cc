#include <waymark/markers/marker_spec.h>

#include <string>

#include <gtest/gtest.h>

#include <waymark/core/error.h>

namespace waymark {
namespace {

// The message of the InvalidArgument that parsing `text` throws ("" if it does not throw).
std::string parse_error(const std::string& text) {
  try {
    parse_marker_spec(text);
  } catch (const InvalidArgument& error) {
    return error.what();
  }
  return "";
}

TEST(MarkerSpec, ParsesFamilyIdAndSide) {
  const MarkerSpec spec = parse_marker_spec("marker:apriltag_36h11:12:80mm");
  ASSERT_NE(spec.family, nullptr);
  EXPECT_EQ(spec.family->name(), "apriltag_36h11");
  EXPECT_EQ(spec.id, 12);
  EXPECT_DOUBLE_EQ(spec.side_m, 0.08);
  EXPECT_EQ(spec.describe(), "marker:apriltag_36h11:12:80mm");

  const MarkerSpec aruco = parse_marker_spec("marker:aruco_6x6_250:249:0.2m");
  EXPECT_EQ(aruco.family->name(), "aruco_6x6_250");
  EXPECT_EQ(aruco.id, 249);
  EXPECT_DOUBLE_EQ(aruco.side_m, 0.2);
}

TEST(MarkerSpec, UnknownFamilyListsTheKnownOnes) {
  const std::string message = parse_error("marker:apriltag_36h12:0:80mm");
  EXPECT_NE(message.find("'marker:apriltag_36h12:0:80mm'"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown marker family 'apriltag_36h12'"), std::string::npos) << message;
  EXPECT_NE(message.find("apriltag_41h12"), std::string::npos) << message;
}

TEST(MarkerSpec, IdOutOfRangeGivesTheCount) {
  const std::string message = parse_error("marker:apriltag_36h11:587:80mm");
  EXPECT_NE(message.find("id 587 is out of range"), std::string::npos) << message;
  EXPECT_NE(message.find("587 ids (0..586)"), std::string::npos) << message;
  EXPECT_NE(parse_error("marker:apriltag_36h11:-1:80mm").find("out of range"), std::string::npos);
}

TEST(MarkerSpec, SideNeedsAUnit) {
  const std::string message = parse_error("marker:apriltag_36h11:0:80");
  EXPECT_NE(message.find("no unit"), std::string::npos) << message;
  EXPECT_NE(message.find("'marker:apriltag_36h11:0:80'"), std::string::npos) << message;
}

TEST(MarkerSpec, MalformedTextsSayWhatIsExpected) {
  for (const char* text : {"checkerboard:9x6:25mm", "marker", "marker:apriltag_36h11",
                           "marker:apriltag_36h11:0", "marker:apriltag_36h11:x:80mm",
                           "marker:apriltag_36h11::80mm", "marker:apriltag_36h11:1.5:80mm"}) {
    const std::string message = parse_error(text);
    EXPECT_NE(message.find("expected marker:FAMILY:ID:SIDE"), std::string::npos)
        << text << ": " << message;
  }
}

}  // namespace
}  // namespace waymark
