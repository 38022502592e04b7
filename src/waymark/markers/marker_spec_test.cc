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

TEST(MarkerSpec, BorderSideOfReversedBordersGivesTheLargerPrintedSquare) {
  // apriltag_41h12: AprilTag's tag size is the 5-cell border square of the 9-cell marker.
  const MarkerSpec spec = parse_marker_spec("marker:apriltag_41h12:0:border=50mm");
  EXPECT_EQ(spec.family->name(), "apriltag_41h12");
  EXPECT_EQ(spec.side_form, MarkerSideForm::kBorder);
  EXPECT_DOUBLE_EQ(spec.side_m, 0.09);
  EXPECT_DOUBLE_EQ(parse_marker_spec("marker:apriltag_41h12:0:90mm").side_m, spec.side_m);
  // apriltag_52h13: a 6-cell border square in 10 cells.
  EXPECT_DOUBLE_EQ(parse_marker_spec("marker:apriltag_52h13:3:border=6cm").side_m, 0.1);
}

TEST(MarkerSpec, BorderSideOfArucoAndClassicAprilTagIsThePrintedSide) {
  for (const char* family : {"apriltag_36h11", "aruco_6x6_250", "artag"}) {
    const std::string prefix = std::string("marker:") + family + ":1:";
    EXPECT_DOUBLE_EQ(parse_marker_spec(prefix + "border=80mm").side_m,
                     parse_marker_spec(prefix + "80mm").side_m)
        << family;
    EXPECT_DOUBLE_EQ(parse_marker_spec(prefix + "printed=80mm").side_m, 0.08) << family;
  }
}

TEST(MarkerSpec, DescribeRoundTripsTheFormWritten) {
  for (const char* text :
       {"marker:apriltag_41h12:0:90mm", "marker:apriltag_41h12:0:printed=90mm",
        "marker:apriltag_41h12:0:border=50mm", "marker:apriltag_circle49h12:7:border=25mm",
        "marker:apriltag_36h11:5:border=80mm", "marker:aruco_4x4_50:3:printed=1.2m"}) {
    EXPECT_EQ(parse_marker_spec(text).describe(), text);
  }
  // Lengths come back in format_length's unit, the form unchanged.
  const MarkerSpec inches = parse_marker_spec("marker:apriltag_custom48h12:2:border=1.5in");
  EXPECT_EQ(inches.describe(), "marker:apriltag_custom48h12:2:border=38.1mm");
  EXPECT_NEAR(parse_marker_spec(inches.describe()).side_m, inches.side_m, 1e-12);
}

TEST(MarkerSpec, BadSideFormsNameTheTextAndTheAcceptedForms) {
  for (const char* text :
       {"marker:apriltag_41h12:0:border=", "marker:apriltag_41h12:0:printed=",
        "marker:apriltag_41h12:0:foo=50mm", "marker:apriltag_41h12:0:=50mm",
        "marker:apriltag_41h12:0:border=50", "marker:apriltag_41h12:0:50",
        "marker:apriltag_41h12:0:border=-50mm", "marker:apriltag_41h12:0:border=border=50mm"}) {
    const std::string message = parse_error(text);
    // Appended piecewise: g++ 12 warns falsely (-Wrestrict) on "'" + std::string.
    std::string quoted = "target '";
    quoted += text;
    quoted += '\'';
    EXPECT_NE(message.find(quoted), std::string::npos) << message;
    EXPECT_NE(message.find("printed=80mm"), std::string::npos) << message;
    EXPECT_NE(message.find("border=LENGTH"), std::string::npos) << message;
  }
  EXPECT_NE(parse_error("marker:apriltag_41h12:0:border=").find("'border=' has no length"),
            std::string::npos);
  EXPECT_NE(parse_error("marker:apriltag_41h12:0:foo=50mm").find("'foo='"), std::string::npos);
  EXPECT_NE(parse_error("marker:apriltag_41h12:0:border=50").find("no unit"), std::string::npos);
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

std::string family_parse_error(const std::string& text) {
  try {
    parse_marker_family_spec(text);
  } catch (const InvalidArgument& error) {
    return error.what();
  }
  return "";
}

TEST(MarkerFamilySpec, ParsesFamilyAndSideInEachForm) {
  const MarkerFamilySpec plain = parse_marker_family_spec("marker:apriltag_36h11:80mm");
  ASSERT_NE(plain.family, nullptr);
  EXPECT_EQ(plain.family->name(), "apriltag_36h11");
  EXPECT_DOUBLE_EQ(plain.side_m, 0.08);
  EXPECT_EQ(plain.side_form, MarkerSideForm::kPlain);
  EXPECT_DOUBLE_EQ(parse_marker_family_spec("marker:aruco_6x6_250:printed=5cm").side_m, 0.05);
  // The same 90 mm apriltag_41h12 as marker:apriltag_41h12:0:border=50mm.
  const MarkerFamilySpec border = parse_marker_family_spec("marker:apriltag_41h12:border=50mm");
  EXPECT_EQ(border.side_form, MarkerSideForm::kBorder);
  EXPECT_DOUBLE_EQ(border.side_m, parse_marker_spec("marker:apriltag_41h12:0:border=50mm").side_m);
  for (const char* text : {"marker:apriltag_36h11:80mm", "marker:aruco_6x6_250:printed=50mm",
                           "marker:apriltag_41h12:border=50mm"}) {
    EXPECT_EQ(parse_marker_family_spec(text).describe(), text);
  }
}

TEST(MarkerFamilySpec, BadTextsNameTheProblemAndTheForm) {
  struct Case {
    const char* text;
    const char* why;
  };
  for (const Case& c :
       {Case{"marker:apriltag_36h11:80", "no unit"},
        Case{"marker:apriltag_36h12:80mm", "unknown marker family 'apriltag_36h12'"},
        Case{"marker:apriltag_36h11:0:80mm", "it names an id"},
        Case{"marker:apriltag_36h11", "the side is missing"},
        Case{"checkerboard:9x6:25mm", "not a marker"},
        Case{"marker:apriltag_41h12:foo=50mm", "'foo='"}}) {
    const std::string message = family_parse_error(c.text);
    EXPECT_NE(message.find(c.why), std::string::npos) << c.text << ": " << message;
    EXPECT_NE(message.find(c.text), std::string::npos) << message;
  }
  EXPECT_NE(family_parse_error("marker:apriltag_36h11:80").find("expected marker:FAMILY:SIDE"),
            std::string::npos);
}

}  // namespace
}  // namespace waymark
