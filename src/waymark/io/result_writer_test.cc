#include <waymark/io/result_writer.h>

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
