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

constexpr std::string_view kFamilyForm =
    "marker:FAMILY:SIDE (every marker of the family) with SIDE the printed square's side with a "
    "unit (80mm or printed=80mm) or border=LENGTH, the border square's side as AprilTag 3 "
    "measures the tag, e.g. marker:apriltag_36h11:80mm or marker:apriltag_41h12:border=50mm";

constexpr std::string_view kPrintedKey = "printed";
constexpr std::string_view kBorderKey = "border";

std::string describe_side(const MarkerFamily& family, double side_m, MarkerSideForm form) {
  switch (form) {
    case MarkerSideForm::kPrinted:
      return std::string(kPrintedKey) + "=" + format_length(side_m);
    case MarkerSideForm::kBorder:
      return std::string(kBorderKey) + "=" + format_length(border_side_m(family, side_m));
    case MarkerSideForm::kPlain:
      break;
  }
  return format_length(side_m);
}

const MarkerFamily& parse_family(std::string_view name, const std::string& spec) {
  try {
    return marker_family(name);
  } catch (const InvalidArgument& error) {
    throw InvalidArgument("target '" + spec + "': " + error.what());
  }
}

struct ParsedSide {
  double side_m = 0;  // the printed square's
  MarkerSideForm form = MarkerSideForm::kPlain;
};

// SIDE in its three forms; `bad` makes the exception for a reason.
template <typename Bad>
ParsedSide parse_side(const MarkerFamily& family, std::string_view side_text, const Bad& bad) {
  ParsedSide parsed;
  if (const std::size_t equals = side_text.find('='); equals != std::string_view::npos) {
    const std::string_view key = side_text.substr(0, equals);
    if (key == kPrintedKey) {
      parsed.form = MarkerSideForm::kPrinted;
    } else if (key == kBorderKey) {
      parsed.form = MarkerSideForm::kBorder;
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
  parsed.side_m =
      parsed.form == MarkerSideForm::kBorder ? printed_side_m(family, given_m) : given_m;
  return parsed;
}

}  // namespace

std::string MarkerSpec::describe() const {
  return "marker:" + std::string(family->name()) + ":" + std::to_string(id) + ":" +
         describe_side(*family, side_m, side_form);
}

std::string MarkerFamilySpec::describe() const {
  return "marker:" + std::string(family->name()) + ":" + describe_side(*family, side_m, side_form);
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
  parsed.family = &parse_family(text.substr(first + 1, second - first - 1), spec);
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
  const ParsedSide side = parse_side(*parsed.family, text.substr(third + 1), bad);
  parsed.side_m = side.side_m;
  parsed.side_form = side.form;
  return parsed;
}

MarkerFamilySpec parse_marker_family_spec(std::string_view text) {
  const std::string spec(text);
  const auto bad = [&](const std::string& why) {
    return InvalidArgument("target '" + spec + "': " + why + "; expected " +
                           std::string(kFamilyForm));
  };
  const std::size_t first = text.find(':');
  if (first == std::string_view::npos || text.substr(0, first) != "marker") {
    throw bad("not a marker");
  }
  const std::size_t second = text.find(':', first + 1);
  if (second == std::string_view::npos) throw bad("the side is missing");
  if (text.find(':', second + 1) != std::string_view::npos) {
    throw bad("it names an id; this target takes every marker of the family");
  }
  MarkerFamilySpec parsed;
  parsed.family = &parse_family(text.substr(first + 1, second - first - 1), spec);
  const ParsedSide side = parse_side(*parsed.family, text.substr(second + 1), bad);
  parsed.side_m = side.side_m;
  parsed.side_form = side.form;
  return parsed;
}

}  // namespace waymark
