#include <waymark/io/result_writer.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <waymark/core/error.h>

namespace waymark {
namespace {

// A stream buffer that records how often it was flushed, to see per-line flushing.
class CountingBuffer : public std::stringbuf {
 public:
  int syncs = 0;

 protected:
  int sync() override {
    ++syncs;
    return std::stringbuf::sync();
  }
};

TEST(JsonLinesWriter, OneObjectPerLineFlushedEach) {
  CountingBuffer buffer;
  std::ostream out(&buffer);
  JsonLinesWriter writer(out);
  writer.write({{"frame", 0}, {"detected", false}});
  EXPECT_EQ(buffer.syncs, 1);
  writer.write({{"frame", 1}, {"detected", true}, {"name", "a\nb"}, {"x_m", 0.25}});
  EXPECT_EQ(buffer.syncs, 2);
  EXPECT_EQ(buffer.str(),
            "{\"detected\":false,\"frame\":0}\n"
            "{\"detected\":true,\"frame\":1,\"name\":\"a\\nb\",\"x_m\":0.25}\n");
}

TEST(JsonLinesWriter, NonFiniteIsNullAndNonObjectRejected) {
  std::ostringstream out;
  JsonLinesWriter writer(out);
  writer.write({{"error_px", std::numeric_limits<double>::quiet_NaN()}});
  EXPECT_EQ(out.str(), "{\"error_px\":null}\n");
  EXPECT_THROW(writer.write(nlohmann::json::array({1, 2})), InvalidArgument);
}

TEST(JsonLinesWriter, FailedStreamIsIoErrorNamingIt) {
  std::ostringstream out;
  out.setstate(std::ios::badbit);
  JsonLinesWriter writer(out, "results.jsonl");
  try {
    writer.write({{"frame", 0}});
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("results.jsonl"), std::string::npos) << e.what();
  }
}

TEST(RoundedByUnit, RoundsByTheKeysUnitAndKeepsTheRest) {
  const nlohmann::json record = {
      {"time_s", 0.041708375041708375},
      {"detect_ms", 1.23456789},
      {"boards",
       {{{"corners_px", {{100.123456789, 200.98765}, {-0.00001, 3.0}}},
         {"tvec_m", {0.0123456789, -0.5, 1.0000004}},
         {"sigma_mm", {0.12345678, 2.0}},
         {"rpy_deg", {179.99999, -12.345678, 0.5}},
         {"rvec", {3.14159265358979, 0.0, -1e-9}},
         {"quaternion_wxyz", {0.70710678118, 0.0, 0.70710678118, 0.0}},
         {"corner_quality", {0.123456789}},
         {"reprojection_rms_px", std::numeric_limits<double>::quiet_NaN()}}}},
      {"frame", 7},
      {"k1", -0.25023456789}};
  const nlohmann::json r = rounded_by_unit(record);
  EXPECT_EQ(r["time_s"].get<double>(), 0.041708);
  EXPECT_EQ(r["detect_ms"].get<double>(), 1.235);
  const nlohmann::json& board = r["boards"][0];
  EXPECT_EQ(board["corners_px"][0][0].get<double>(), 100.1235);
  EXPECT_EQ(board["corners_px"][0][1].get<double>(), 200.9877);
  EXPECT_EQ(board["corners_px"][1][0].dump(), "0.0");  // rounded to zero, without a sign
  EXPECT_EQ(board["tvec_m"][0].get<double>(), 0.012346);
  EXPECT_EQ(board["tvec_m"][2].get<double>(), 1.0);
  EXPECT_EQ(board["sigma_mm"][0].get<double>(), 0.123);
  EXPECT_EQ(board["rpy_deg"][0].get<double>(), 180.0);
  EXPECT_EQ(board["rpy_deg"][1].get<double>(), -12.3457);
  EXPECT_EQ(board["rvec"][0].get<double>(), 3.141593);
  EXPECT_EQ(board["quaternion_wxyz"][0].get<double>(), 0.707107);
  // No unit in the name: kept as computed.
  EXPECT_EQ(board["corner_quality"][0].get<double>(), 0.123456789);
  EXPECT_EQ(r["k1"].get<double>(), -0.25023456789);
  EXPECT_EQ(r["frame"].get<int>(), 7);
  EXPECT_TRUE(std::isnan(board["reprojection_rms_px"].get<double>()));
  // What a reader sees: short numbers.
  EXPECT_EQ(r["boards"][0]["corners_px"].dump(), "[[100.1235,200.9877],[0.0,3.0]]");
}

TEST(CsvWriter, HeaderThenRowsWithQuoting) {
  CountingBuffer buffer;
  std::ostream out(&buffer);
  CsvWriter writer(out, {"frame", "name", "x_m"});
  writer.write_row({"0", "plain", "0.5"});
  writer.write_row({"1", "with,comma", "say \"hi\""});
  writer.write_row({"2", "two\nlines", ""});
  EXPECT_EQ(buffer.syncs, 4);
  EXPECT_EQ(buffer.str(),
            "frame,name,x_m\n"
            "0,plain,0.5\n"
            "1,\"with,comma\",\"say \"\"hi\"\"\"\n"
            "2,\"two\nlines\",\n");
}

TEST(CsvWriter, WrongCellCountAndEmptyHeaderAreRejected) {
  std::ostringstream out;
  EXPECT_THROW(CsvWriter(out, {}), InvalidArgument);
  CsvWriter writer(out, {"a", "b"});
  EXPECT_THROW(writer.write_row({"1"}), InvalidArgument);
  EXPECT_THROW(writer.write_row({"1", "2", "3"}), InvalidArgument);
  EXPECT_EQ(out.str(), "a,b\n");
}

TEST(CsvWriter, FailedStreamIsIoError) {
  std::ostringstream out;
  CsvWriter writer(out, {"a"});
  out.setstate(std::ios::failbit);
  EXPECT_THROW(writer.write_row({"1"}), IoError);
}

TEST(CsvNumber, ShortestRoundTrip) {
  EXPECT_EQ(csv_number(0.1), "0.1");
  EXPECT_EQ(csv_number(-3), "-3");
  EXPECT_EQ(csv_number(1e-7), "1e-07");
  for (double value : {5.3591573396163199e+02, 1.0 / 3.0, -2.8122100441115472e-04}) {
    EXPECT_EQ(std::stod(csv_number(value)), value) << csv_number(value);
  }
  EXPECT_EQ(csv_number(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(csv_number(-std::numeric_limits<double>::infinity()), "-inf");
}

}  // namespace
}  // namespace waymark
