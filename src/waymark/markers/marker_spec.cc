#include <waymark/markers/marker_spec.h>

#include <charconv>

#include <waymark/core/error.h>
#include <waymark/core/units.h>

namespace waymark {
namespace {

constexpr std::string_view kMarkerForm =
    "marker:FAMILY:ID:SIDE with SIDE the printed square's side with a unit, e.g. "
    "marker:apriltag_36h11:0:80mm";

}  // namespace

std::string MarkerSpec::describe() const {
  return "marker:" + std::string(family->name()) + ":" + std::to_string(id) + ":" +
         format_length(side_m);
}

MarkerSpec parse_marker_spec(std::string_view text) {
  const std::string spec(text);
  const auto bad = [&](const std::string& why) {
    return InvalidArgument("target '" + spec + "': " + why + "; expected " +
                           std::string(kMarkerForm));
  };
  const std::size_t first = text.find(':');
  if (first == std::string_view::npos || text.substr(0, first) != "marker") {
    throw bad("not a marker");
  }
  const std::size_t second = text.find(':', first + 1);
  if (second == std::string_view::npos) throw bad("the id and the side are missing");
  const std::size_t third = text.find(':', second + 1);
  if (third == std::string_view::npos) throw bad("the side is missing");
  MarkerSpec parsed;
  try {
    parsed.family = &marker_family(text.substr(first + 1, second - first - 1));
  } catch (const InvalidArgument& error) {
    throw InvalidArgument("target '" + spec + "': " + error.what());
  }
  const std::string_view id_text = text.substr(second + 1, third - second - 1);
  const auto [end, ec] =
      std::from_chars(id_text.data(), id_text.data() + id_text.size(), parsed.id);
  if (ec != std::errc() || end != id_text.data() + id_text.size() || id_text.empty()) {
    throw bad("id '" + std::string(id_text) + "' is not a whole number");
  }
  if (!parsed.family->has_id(parsed.id)) {
    throw InvalidArgument("target '" + spec + "': id " + std::to_string(parsed.id) +
                          " is out of range; " + std::string(parsed.family->name()) + " has " +
                          std::to_string(parsed.family->code_count()) + " ids (0.." +
                          std::to_string(parsed.family->code_count() - 1) + ")");
  }
  try {
    parsed.side_m = parse_length_m(text.substr(third + 1));
  } catch (const InvalidArgument& error) {
    throw InvalidArgument("target '" + spec + "': " + error.what());
  }
  return parsed;
}

}  // namespace waymark
