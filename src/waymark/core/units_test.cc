#include <waymark/core/units.h>

#include <gtest/gtest.h>

#include <waymark/core/error.h>

namespace waymark {
namespace {

TEST(Units, ParsesEveryUnit) {
  EXPECT_DOUBLE_EQ(parse_length_m("28mm"), 0.028);
  EXPECT_DOUBLE_EQ(parse_length_m("2.8cm"), 0.028);
  EXPECT_DOUBLE_EQ(parse_length_m("0.028m"), 0.028);
  EXPECT_DOUBLE_EQ(parse_length_m("1in"), 0.0254);
}

TEST(Units, RejectsMissingOrUnknownUnitAndNonPositive) {
  EXPECT_THROW(parse_length_m("28"), InvalidArgument);
  EXPECT_THROW(parse_length_m("28 mm"), InvalidArgument);
  EXPECT_THROW(parse_length_m("28ft"), InvalidArgument);
  EXPECT_THROW(parse_length_m("mm"), InvalidArgument);
  EXPECT_THROW(parse_length_m("-5mm"), InvalidArgument);
  EXPECT_THROW(parse_length_m("0m"), InvalidArgument);
  EXPECT_THROW(parse_length_m(""), InvalidArgument);
}

TEST(Units, MessageNamesTheText) {
  try {
    parse_length_m("28");
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("'28'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("unit"), std::string::npos);
  }
}

TEST(Units, NumbersBeyondDoubleAreOutOfRangeNotMissing) {
  for (const char* text : {"1e400mm", "1e-400mm"}) {
    try {
      parse_length_m(text);
      FAIL() << text;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
    }
  }
}

TEST(Units, FormatRoundTrips) {
  for (double m : {0.028, 0.5, 1.5, 3.0}) EXPECT_DOUBLE_EQ(parse_length_m(format_length(m)), m);
}

}  // namespace
}  // namespace waymark
