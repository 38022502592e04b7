#include <waymark/core/bilinear.h>

#include <cstdint>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

namespace waymark {
namespace {

// A 7 x 5 image of distinct greys, so that any wrong pixel or weight shows.
struct TestImage {
  static constexpr int kWidth = 7;
  static constexpr int kHeight = 5;
  std::vector<std::uint8_t> pixels;
  GrayImageView view;

  TestImage() : pixels(kWidth * kHeight) {
    for (int i = 0; i < kWidth * kHeight; ++i)
      pixels[i] = static_cast<std::uint8_t>((i * 37) % 251);
    view = GrayImageView{pixels.data(), kWidth, kHeight, kWidth};
  }
};

TEST(SampleLine, GivesTheGreysOfBilinearOrNoneOneByOne) {
  const TestImage image;
  // Lines in every direction, through the image and out of it, with the spacings measure_side uses.
  const double directions[][2] = {{1, 0}, {0, 1}, {-1, 0}, {0.6, 0.8}, {-0.8, 0.6}, {0.28, -0.96}};
  for (const auto& d : directions) {
    for (const double spacing : {1.0, 0.5, 0.25}) {
      for (double x0 = -0.5; x0 <= 6.5; x0 += 0.75) {
        for (double y0 = -0.5; y0 <= 4.5; y0 += 0.625) {
          for (const auto& [first, last] : {std::pair{-3, 3}, {-1, 1}, {0, 5}, {-8, -2}}) {
            std::vector<double> line(static_cast<std::size_t>(last - first + 1));
            const bool inside =
                sample_line(image.view, x0, y0, d[0], d[1], spacing, first, last, line.data());
            bool all_inside = true;
            for (int k = first; k <= last; ++k) {
              const std::optional<double> grey = bilinear_or_none(
                  image.view, x0 + (k * spacing) * d[0], y0 + (k * spacing) * d[1]);
              if (!grey) {
                all_inside = false;
              } else if (inside) {
                // Bit for bit: the same arithmetic at the same positions.
                EXPECT_EQ(line[static_cast<std::size_t>(k - first)], *grey);
              }
            }
            EXPECT_EQ(inside, all_inside) << x0 << ", " << y0 << " along " << d[0] << ", " << d[1];
          }
        }
      }
    }
  }
}

TEST(SampleLine, RefusesImagesTooSmallForBilinearLookup) {
  const std::uint8_t pixel = 9;
  const GrayImageView one{&pixel, 1, 1, 1};
  double grey = 0;
  EXPECT_FALSE(sample_line(one, 0, 0, 1, 0, 1, 0, 0, &grey));
}

}  // namespace
}  // namespace waymark
