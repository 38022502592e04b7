#pragma once
// Result sinks: JSON lines (one object per frame, what programs read) and CSV (what
// spreadsheets and plotting scripts read). Both write to any std::ostream: std::cout for a
// live pipe, a std::ofstream for a file.

#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace waymark {

// Writes one compact JSON object per line and flushes after each, so a consumer reading a
// pipe sees every frame as soon as it is written. Keys come out sorted (nlohmann::json keeps
// objects sorted), so every line of a stream has the same field order. Non-finite numbers (NaN,
// inf) are written as null, as JSON has no such values.
class JsonLinesWriter {
 public:
  // `out` must outlive the writer. `name` (a file path, "stdout") names the stream in errors.
  explicit JsonLinesWriter(std::ostream& out, std::string name = "output");

  // Throws InvalidArgument when `object` is not a JSON object, IoError when the stream fails
  // (disk full, pipe closed).
  void write(const nlohmann::json& object);

 private:
  std::ostream& out_;
  std::string name_;
};

// Writes CSV (RFC 4180 quoting, "\n" line ends): the header row at construction, then one row
// per write_row, flushed after each. A cell is quoted when it contains a comma, a double quote,
// or a line break; quotes inside it are doubled.
class CsvWriter {
 public:
  // `out` must outlive the writer. Throws InvalidArgument for an empty header, IoError when
  // the header cannot be written.
  CsvWriter(std::ostream& out, std::vector<std::string> header, std::string name = "output");

  // Throws InvalidArgument unless `cells` has one cell per header column, IoError when the
  // stream fails.
  void write_row(const std::vector<std::string>& cells);

  const std::vector<std::string>& header() const { return header_; }

 private:
  void write_line(const std::vector<std::string>& cells);

  std::ostream& out_;
  std::vector<std::string> header_;
  std::string name_;
};

// `record` with its numbers rounded to what their unit makes meaningful, so that a record fits on
// a screen: the unit is read from the key, as waymark's field names carry it. Numbers under a
// key ending in _px get 4 decimals (1e-4 px), _m and _s 6 (a micrometre, a microsecond), _deg 4,
// _ms and _mm 3; under `rvec` (radians) and `quaternion_wxyz` 6. Arrays under such a key
// (corners_px:
// [[x, y], ...]) are rounded throughout; numbers under any other key (counts, distortion
// coefficients, grey levels) are kept as they are, as are non-finite numbers.
nlohmann::json rounded_by_unit(const nlohmann::json& record);

// The shortest text that reads back as exactly `value` ("0.1", "1e-07", "-3"), for CSV
// cells; "nan", "inf" and "-inf" for non-finite values.
std::string csv_number(double value);

}  // namespace waymark
