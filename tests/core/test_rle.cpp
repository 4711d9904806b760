#include <gtest/gtest.h>

#include <random>

#include "pvr/core/error.hpp"
#include "pvr/core/rle.hpp"

namespace pvr {
namespace {

TEST(Rle, RoundTripsRunsLiteralsAndEdges) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t pixels = rng() % 700;
    std::vector<std::uint8_t> rgb;
    while (rgb.size() < pixels * 3) {
      const std::uint8_t v[3] = {std::uint8_t(rng() % 3), std::uint8_t(rng() % 2), 7};
      const std::size_t run = (rng() % 4 == 0) ? rng() % 300 : 1;
      for (std::size_t k = 0; k < run && rgb.size() < pixels * 3; ++k) rgb.insert(rgb.end(), v, v + 3);
    }
    EXPECT_EQ(rle_decode_rgb8(rle_encode_rgb8(rgb), pixels), rgb);
  }
}

TEST(Rle, ShrinksBackground) {
  const std::vector<std::uint8_t> black(512 * 512 * 3, 0);
  EXPECT_LT(rle_encode_rgb8(black).size(), black.size() / 30);
}

TEST(Rle, RejectsMalformedCode) {
  EXPECT_THROW(rle_decode_rgb8({0x05, 1, 2, 3}, 6), Error);   // literal run cut short
  EXPECT_THROW(rle_decode_rgb8({0xff, 1, 2, 3}, 10), Error);  // decodes to 129 > 10 pixels
  EXPECT_THROW(rle_decode_rgb8({0x80, 1, 2, 3}, 3), Error);   // 2 pixels, 3 expected
  EXPECT_THROW(rle_decode_rgb8({0x80, 1}, 2), Error);         // repeat without its pixel
  EXPECT_NO_THROW(rle_decode_rgb8({0x80, 1, 2, 3}, 2));
}

}  // namespace
}  // namespace pvr
