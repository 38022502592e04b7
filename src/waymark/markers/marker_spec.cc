#include <waymark/markers/marker_spec.h>

#include <charconv>

#include <waymark/core/error.h>
#include <waymark/core/units.h>
#include <waymark/markers/marker_geometry.h>

namespace waymark {
namespace {

constexpr std::string_view kMarkerForm =
    "marker:FAMILY:ID:SIDE with SIDE the printed square's side with a unit (80mm or "
    "printed=80mm) or border=LENGTH, the border square's side as AprilTag 3 measures the tag, "
    "e.g. marker:apriltag_36h11:0:80mm or marker:apriltag_41h12:0:border=50mm";

constexpr std::string_view kPrintedKey = "printed";
constexpr std::string_view kBorderKey = "border";

}  // namespace

std::string MarkerSpec::describe() const {
  std::string side;
  switch (side_form) {
    case MarkerSideForm::kPlain:
      side = format_length(side_m);
      break;
    case MarkerSideForm::kPrinted:
      side = std::string(kPrintedKey) + "=" + format_length(side_m);
      break;
    case MarkerSideForm::kBorder:
      side = std::string(kBorderKey) + "=" + format_length(border_side_m(*family, side_m));
      break;
  }
  return "marker:" + std::string(family->name()) + ":" + std::to_string(id) + ":" + side;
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
  std::string_view side_text = text.substr(third + 1);
  if (const std::size_t equals = side_text.find('='); equals != std::string_view::npos) {
    const std::string_view key = side_text.substr(0, equals);
    if (key == kPrintedKey) {
      parsed.side_form = MarkerSideForm::kPrinted;
    } else if (key == kBorderKey) {
      parsed.side_form = MarkerSideForm::kBorder;
    } else {
      throw bad("the side '" + std::string(side_text) + "' starts with '" + std::string(key) +
                "=', which is neither printed= nor border=");
    }
    side_text = side_text.substr(equals + 1);
    if (side_text.empty()) throw bad("'" + std::string(key) + "=' has no length after it");
  }
  double given_m = 0;
  try {
    given_m = parse_length_m(side_text);
  } catch (const InvalidArgument& error) {
    throw bad(error.what());
  }
  parsed.side_m = parsed.side_form == MarkerSideForm::kBorder
                      ? printed_side_m(*parsed.family, given_m)
                      : given_m;
  return parsed;
}

}  // namespace waymark
