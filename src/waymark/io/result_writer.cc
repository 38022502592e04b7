#include <waymark/io/result_writer.h>

#include <charconv>
#include <cmath>
#include <string_view>
#include <utility>

#include <waymark/core/error.h>

namespace waymark {
namespace {

void check_stream(const std::ostream& out, const std::string& name) {
  if (!out) {
    throw IoError("cannot write results to " + name +
                  ": the stream failed (disk full, or the reading end of a pipe closed?)");
  }
}

std::string quoted_if_needed(const std::string& cell) {
  if (cell.find_first_of(",\"\r\n") == std::string::npos) return cell;
  std::string out = "\"";
  for (char c : cell) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

}  // namespace

namespace {

// Decimals for numbers under `key`, or -1 to keep them as they are.
int decimals_for_key(std::string_view key) {
  if (key == "rvec" || key == "quaternion_wxyz") return 6;
  const auto ends_with = [&](std::string_view suffix) { return key.ends_with(suffix); };
  if (ends_with("_px") || ends_with("_deg")) return 4;
  if (ends_with("_ms") || ends_with("_mm")) return 3;
  if (ends_with("_m") || ends_with("_s")) return 6;
  return -1;
}

void round_numbers(nlohmann::json& value, int decimals) {
  if (value.is_number_float()) {
    const double x = value.get<double>();
    if (!std::isfinite(x)) return;
    const double scale = std::pow(10.0, decimals);
    const double rounded = std::round(x * scale) / scale;
    value = rounded == 0 ? 0.0 : rounded;  // no "-0.0"
  } else if (value.is_array()) {
    for (nlohmann::json& element : value) round_numbers(element, decimals);
  }
}

void round_members(nlohmann::json& value) {
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      const int decimals = decimals_for_key(it.key());
      if (decimals >= 0 && !it.value().is_object()) {
        round_numbers(it.value(), decimals);
      } else {
        round_members(it.value());
      }
    }
  } else if (value.is_array()) {
    for (nlohmann::json& element : value) round_members(element);
  }
}

}  // namespace

nlohmann::json rounded_by_unit(const nlohmann::json& record) {
  nlohmann::json rounded = record;
  round_members(rounded);
  return rounded;
}

JsonLinesWriter::JsonLinesWriter(std::ostream& out, std::string name)
    : out_(out), name_(std::move(name)) {}

void JsonLinesWriter::write(const nlohmann::json& object) {
  if (!object.is_object()) {
    throw InvalidArgument("a JSON lines record must be a JSON object, got a " +
                          std::string(object.type_name()));
  }
  // dump() never breaks lines in compact form; replacing invalid UTF-8 keeps one bad string
  // (a file name) from losing the whole record.
  out_ << object.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  out_.flush();
  check_stream(out_, name_);
}

CsvWriter::CsvWriter(std::ostream& out, std::vector<std::string> header, std::string name)
    : out_(out), header_(std::move(header)), name_(std::move(name)) {
  if (header_.empty()) throw InvalidArgument("a CSV header needs at least one column");
  write_line(header_);
}

void CsvWriter::write_row(const std::vector<std::string>& cells) {
  if (cells.size() != header_.size()) {
    throw InvalidArgument("CSV row has " + std::to_string(cells.size()) + " cells, the header " +
                          std::to_string(header_.size()) + " columns");
  }
  write_line(cells);
}

void CsvWriter::write_line(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) line += ',';
    line += quoted_if_needed(cells[i]);
  }
  line += '\n';
  out_ << line;
  out_.flush();
  check_stream(out_, name_);
}

std::string csv_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace waymark
