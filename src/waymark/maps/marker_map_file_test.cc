#include <waymark/maps/marker_map_file.h>

#include <random>
#include <string>

#include <gtest/gtest.h>

#include <waymark/core/error.h>
#include <waymark/io/temp_folder_test.h>
#include <waymark/markers/test_rng_test.h>

namespace waymark {
namespace {

const char* const kExampleMap = WAYMARK_SOURCE_DIR "/examples/maps/a4_six_markers.yaml";

// One good marker, as lines 2-6 of a file whose line 1 is "markers:".
const std::string kGoodMarker =
    "  - family: apriltag_36h11\n"
    "    id: 1\n"
    "    side_m: 0.05\n"
    "    map_from_marker: {translation_m: [0, 0, 0], quaternion_wxyz: [1, 0, 0, 0]}\n"
    "    metadata: {station: dock A}\n";

std::string load_error(const std::string& yaml) {
  try {
    parse_marker_map_yaml(yaml, "map.yaml");
  } catch (const FormatError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MarkerMapFile, ExampleMapLoadsWithPosesAndMetadata) {
  const MarkerMap map = load_marker_map(kExampleMap);
  ASSERT_EQ(map.markers().size(), 6u);
  EXPECT_EQ(map.family_names(), std::vector<std::string>{"apriltag_36h11"});
  const MapMarker* five = map.find(marker_family("apriltag_36h11"), 5);
  ASSERT_NE(five, nullptr);
  EXPECT_DOUBLE_EQ(five->side_m, 0.05);
  EXPECT_TRUE(five->map_from_marker.translation_m().isApprox(Eigen::Vector3d(0.1175, -0.075, 0)));
  EXPECT_NEAR(five->map_from_marker.rotation().angularDistance(Eigen::Quaterniond::Identity()), 0,
              1e-12);
  const std::vector<std::pair<std::string, std::string>> metadata = {
      {"station", "sheet A4"}, {"corner", "bottom right"}, {"bay", "7"}};
  EXPECT_EQ(five->metadata, metadata);
  EXPECT_EQ(map.find(marker_family("apriltag_36h11"), 6), nullptr);
  EXPECT_EQ(map.find(marker_family("aruco_6x6_250"), 5), nullptr);
  ASSERT_EQ(map.points().size(), 2u);
  EXPECT_EQ(map.points()[0].name, "sheet centre");
  EXPECT_EQ(map.points()[0].in_map_m, Eigen::Vector3d::Zero());
  EXPECT_EQ(map.points()[1].name, "dock");
  EXPECT_EQ(map.points()[1].in_map_m, Eigen::Vector3d(0, -0.14, 0));
}

TEST(MarkerMapFile, BorderSideGivesThePrintedSide) {
  const MarkerMap map = parse_marker_map_yaml(
      "markers:\n"
      "  - {family: apriltag_41h12, id: 0, border_side_m: 0.05,\n"
      "     map_from_marker: {translation_m: [0, 0, 0], quaternion_wxyz: [0.7071, 0.7071, 0, "
      "0]}}\n",
      "map.yaml");
  EXPECT_NEAR(map.markers().at(0).side_m, 0.09, 1e-12);
  EXPECT_NEAR(map.markers().at(0).map_from_marker.rotation().norm(), 1, 1e-12);
}

TEST(MarkerMapFile, EachBadCaseNamesItsLine) {
  struct Case {
    std::string yaml;
    std::string expected;  // a part of the message, with the line
  };
  const std::string head = "markers:\n" + kGoodMarker;
  const Case cases[] = {
      {head + "  - family: apriltag_99h9\n", "map.yaml:7: markers[1].family: "},
      {head + kGoodMarker, "map.yaml:8: markers[1].id: apriltag_36h11 id 1 is already in the map"},
      {head + "  - {family: apriltag_36h11, id: 587, side_m: 0.05}\n",
       "map.yaml:7: markers[1].id: apriltag_36h11 has ids 0 to 586"},
      {head + "  - {family: apriltag_36h11, id: 2, side_m: 0.05, map_from_marker:\n"
              "      {translation_m: [0, 0], quaternion_wxyz: [1, 0, 0, 0]}}\n",
       "map.yaml:8: markers[1].map_from_marker.translation_m: expected a list [x, y, z]"},
      {head + "  - {family: apriltag_36h11, id: 2, side_m: 0.05, map_from_marker:\n"
              "      {translation_m: [0, 0, 0], quaternion_wxyz: [1, 0, 0, 0.2]}}\n",
       "map.yaml:8: markers[1].map_from_marker.quaternion_wxyz: expected a unit quaternion"},
      {head + "  - {family: apriltag_36h11, id: 2, side_m: 0.05, map_from_marker:\n"
              "      {translation_m: [0, .nan, 0], quaternion_wxyz: [1, 0, 0, 0]}}\n",
       "map.yaml:8: markers[1].map_from_marker.translation_m[1]: expected a finite number"},
      {head + "  - {family: apriltag_36h11, id: 2, side_m: 0.05, map_from_marker:\n"
              "      {translation_m: [0, 0, 0]}}\n",
       "map.yaml:8: markers[1].map_from_marker.quaternion_wxyz: missing"},
      {head + "  - {family: apriltag_36h11, id: 2, side_m: 0.05}\n",
       "map.yaml:7: markers[1].map_from_marker: missing"},
      {head + "  - {family: apriltag_36h11, id: 2,\n"
              "     map_from_marker: {translation_m: [0, 0, 0], quaternion_wxyz: [1, 0, 0, 0]}}\n",
       "map.yaml:7: markers[1].side_m: missing"},
      {head + "  - {family: apriltag_36h11, id: 2, side_m: -0.05}\n",
       "map.yaml:7: markers[1].side_m: must be a positive length"},
      {head + "  - {family: apriltag_36h11, id: 2, side_m: 0.05, size_m: 0.05}\n",
       "map.yaml:7: markers[1].size_m: unknown field"},
      {head + "  - {family: apriltag_36h11, id: 2, side_m: 0.05, metadata: {bay: [1, 2]},\n"
              "     map_from_marker: {translation_m: [0, 0, 0], quaternion_wxyz: [1, 0, 0, 0]}}\n",
       "map.yaml:7: markers[1].metadata.bay: expected a text value"},
      {"markers: []\n", "map.yaml:1: markers: expected a list of at least one marker"},
      {"marker:\n" + kGoodMarker, "map.yaml:1: marker: unknown field"},
      {"markers:\n  - family: [\n", "map.yaml:3: not a valid map file"},
      {head + "points:\n  - {name: dock, in_map_m: [0, 0, 0]}\n  - {name: dock, in_map_m: [1, 0, "
              "0]}\n",
       "map.yaml:9: points[1].name: map point 'dock' is in the map twice"},
      {head + "points:\n  - {name: '', in_map_m: [0, 0, 0]}\n",
       "map.yaml:8: points[0].name: map point: it needs a name"},
      {head + "points:\n  - {name: dock, in_map_m: [0, 0]}\n",
       "map.yaml:8: points[0].in_map_m: expected a list [x, y, z]"},
      {head + "points:\n  - {name: dock}\n", "map.yaml:8: points[0].in_map_m: missing"},
      {head + "points:\n  - {name: dock, in_map_m: [0, 0, 0], yaw_deg: 3}\n",
       "map.yaml:8: points[0].yaw_deg: unknown field"},
      {head + "points: {dock: [0, 0, 0]}\n", "map.yaml:7: points: expected a list"},
  };
  for (const Case& c : cases) {
    const std::string message = load_error(c.yaml);
    EXPECT_NE(message.find(c.expected), std::string::npos)
        << "expected '" << c.expected << "' in '" << message << "' for\n"
        << c.yaml;
  }
}

// Seeded random markers of two families, at any pose, with metadata that YAML would read as
// something other than text if it were written bare.
MarkerMap random_map(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1, 1);
  MarkerMap map;
  for (int i = 0; i < 8; ++i) {
    MapMarker m;
    m.family = &marker_family(i % 2 == 0 ? "apriltag_36h11" : "aruco_6x6_250");
    m.id = i;
    m.side_m = 0.05 + 0.1 * std::abs(unit(rng));
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng)).normalized();
    m.map_from_marker = Rigid3(q, {unit(rng), 10 * unit(rng), 1e-3 * unit(rng)});
    if (i % 3 == 0) m.metadata = {{"bay", "7"}, {"lit", "yes"}, {"note", "a: \"b\", [c] # d"}};
    map.add(std::move(m));
  }
  return map;
}

TEST(MarkerMapFile, SavedMapLoadsBackTheSame) {
  std::mt19937_64 rng = testing::test_rng();
  const MarkerMap map = random_map(rng);
  const TempFolder folder;
  const std::filesystem::path path = folder.path() / "map.yml";
  save_marker_map(map, path);
  const MarkerMap loaded = load_marker_map(path);
  ASSERT_EQ(loaded.markers().size(), map.markers().size());
  for (std::size_t i = 0; i < map.markers().size(); ++i) {
    const MapMarker& a = map.markers()[i];
    const MapMarker& b = loaded.markers()[i];
    EXPECT_EQ(a.family, b.family);
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.side_m, b.side_m);
    EXPECT_EQ(a.map_from_marker.translation_m(), b.map_from_marker.translation_m());
    // The loader renormalises the quaternion, which may change its last bit.
    EXPECT_LT((a.map_from_marker.quaternion_wxyz() - b.map_from_marker.quaternion_wxyz())
                  .lpNorm<Eigen::Infinity>(),
              1e-15);
    EXPECT_EQ(a.metadata, b.metadata);
  }
}

TEST(MarkerMapFile, FailedSaveLeavesNoFile) {
  const TempFolder folder;
  const std::filesystem::path path = folder.path() / "missing_folder" / "map.yml";
  std::mt19937_64 rng = testing::test_rng();
  EXPECT_THROW(save_marker_map(random_map(rng), path), IoError);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(MarkerMapFile, MissingFileIsAnIoError) {
  EXPECT_THROW(load_marker_map("/nonexistent/map.yaml"), IoError);
}

TEST(MarkerMap, RefusesRepeatsAndBadValues) {
  MarkerMap map;
  MapMarker marker{&marker_family("aruco_4x4_50"), 3, 0.05, {}, {}};
  map.add(marker);
  EXPECT_THROW(map.add(marker), InvalidArgument);
  marker.id = 4;
  marker.metadata = {{"bay", "1"}, {"bay", "2"}};
  EXPECT_THROW(map.add(marker), InvalidArgument);
  marker.metadata.clear();
  marker.side_m = 0;
  EXPECT_THROW(map.add(marker), InvalidArgument);
  marker.side_m = 0.05;
  marker.id = 50;
  EXPECT_THROW(map.add(marker), InvalidArgument);
  EXPECT_EQ(map.markers().size(), 1u);
}

}  // namespace
}  // namespace waymark
