// The cells of a marker blurred into each other are read back through the fitted blur, where one
// threshold between the reference levels misreads them.
#include <waymark/detect/internal/blurred_cells.h>

#include <random>

#include <gtest/gtest.h>

namespace waymark::internal {
namespace {

const MarkerFamily& family() { return marker_family("aruco_6x6_250"); }

bool printed_white(std::uint64_t code, int x, int y, int cells) {
  if (x < 0 || y < 0 || x >= cells || y >= cells) return true;  // the quiet ring
  return family().is_white(code, MarkerCell{x, y});
}

// Cell greys of marker `id` under a blur that gives each neighbour `leak` per axis, black 40 and
// white 200, with seeded noise of `noise_grey`.
CellGreys blurred_greys(int id, double leak, double noise_grey, std::uint32_t seed) {
  const int cells = family().grid_cells();
  const std::uint64_t code = family().code(id);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, noise_grey);
  CellGreys greys(cells);
  const double kernel[3] = {leak, 1 - 2 * leak, leak};
  for (int y = -1; y <= cells; ++y) {
    for (int x = -1; x <= cells; ++x) {
      double white = 0;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          white += kernel[dx + 1] * kernel[dy + 1] *
                   (printed_white(code, x + dx, y + dy, cells) ? 1 : 0);
        }
      }
      greys.at(x, y) = 40 + 160 * white + noise(rng);
    }
  }
  return greys;
}

// The colours a threshold halfway between the blurred border's and quiet ring's greys reads.
std::vector<bool> threshold_reading(const CellGreys& greys) {
  const int cells = greys.cells();
  double black = 0;
  double white = 0;
  for (int i = 0; i < cells; ++i) {
    black += greys.at(i, 0) / cells;
    white += greys.at(i, -1) / cells;
  }
  std::vector<bool> colours(static_cast<std::size_t>(cells * cells));
  for (int y = 0; y < cells; ++y) {
    for (int x = 0; x < cells; ++x) {
      colours[static_cast<std::size_t>(y * cells + x)] = greys.at(x, y) > 0.5 * (black + white);
    }
  }
  return colours;
}

int wrong_cells(const std::vector<bool>& colours, int id) {
  const int cells = family().grid_cells();
  int wrong = 0;
  for (int y = 0; y < cells; ++y) {
    for (int x = 0; x < cells; ++x) {
      wrong += colours[static_cast<std::size_t>(y * cells + x)] !=
                       printed_white(family().code(id), x, y, cells)
                   ? 1
                   : 0;
    }
  }
  return wrong;
}

TEST(BlurredCells, ReadsEveryCellWhereAThresholdMisreadsSome) {
  int threshold_wrong = 0;
  for (int id = 0; id < 40; ++id) {
    SCOPED_TRACE(id);
    const CellGreys greys = blurred_greys(id, 0.14, 2.0, 100 + id);
    const std::vector<bool> start = threshold_reading(greys);
    threshold_wrong += wrong_cells(start, id);
    const std::optional<BlurredCells> read = read_blurred_cells(greys, family(), start);
    ASSERT_TRUE(read.has_value());
    EXPECT_EQ(wrong_cells(read->white, id), 0);
    EXPECT_EQ(read->uncertain, 0);
    // The fitted levels are those of the print, not the blurred border's and quiet ring's.
    EXPECT_NEAR(read->levels.black_at(4, 4), 40, 4);
    EXPECT_NEAR(read->levels.white_at(4, 4), 200, 4);
    // Phi(-0.5 / sigma) - Phi(-1.5 / sigma) = 0.14 at sigma = 0.47 cell.
    EXPECT_NEAR(read->blur_sigma_cells, 0.47, 0.02);
  }
  // The case for the model: one threshold reads cells wrong at this blur.
  EXPECT_GT(threshold_wrong, 20);
}

TEST(BlurredCells, BlursBetweenTheLeaksTriedAreReadToo) {
  for (double leak : {0.03, 0.10, 0.17}) {
    for (int id = 0; id < 20; ++id) {
      SCOPED_TRACE(testing::Message() << "leak " << leak << " id " << id);
      const CellGreys greys = blurred_greys(id, leak, 2.0, 200 + id);
      const std::optional<BlurredCells> read =
          read_blurred_cells(greys, family(), threshold_reading(greys));
      ASSERT_TRUE(read.has_value());
      EXPECT_EQ(wrong_cells(read->white, id), 0);
    }
  }
}

TEST(BlurredCells, SharpCellsAreReadToo) {
  const CellGreys greys = blurred_greys(7, 0.0, 2.0, 7);
  const std::optional<BlurredCells> read =
      read_blurred_cells(greys, family(), threshold_reading(greys));
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(wrong_cells(read->white, 7), 0);
}

TEST(BlurredCells, CellsNoBlurredPatternExplainsAreRefused) {
  // Noise as wide as the contrast: no colours and leak explain it to a tenth of the contrast.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> grey(40, 200);
  CellGreys greys(family().grid_cells());
  for (int y = -1; y <= greys.cells(); ++y) {
    for (int x = -1; x <= greys.cells(); ++x) greys.at(x, y) = grey(rng);
  }
  EXPECT_FALSE(read_blurred_cells(greys, family(), threshold_reading(greys)).has_value());
}

TEST(BlurredCells, FamiliesWithoutAQuietRingAreNotRead) {
  const MarkerFamily& reversed = marker_family("apriltag_41h12");
  const CellGreys greys(reversed.grid_cells());
  const std::vector<bool> start(
      static_cast<std::size_t>(reversed.grid_cells() * reversed.grid_cells()), false);
  EXPECT_FALSE(read_blurred_cells(greys, reversed, start).has_value());
}

}  // namespace
}  // namespace waymark::internal
