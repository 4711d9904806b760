#pragma once
// Run-length coding of RGB8 images, PackBits-style over whole pixels: a control
// byte c < 128 is followed by c + 1 literal pixels; c >= 128 by one pixel
// repeated c - 126 times (2..129). Volume renderings are mostly background, so
// frames shrink many times over (the ratio is reported by the collector).
#include <cstdint>
#include <vector>

namespace pvr {

std::vector<std::uint8_t> rle_encode_rgb8(const std::vector<std::uint8_t>& rgb);
// Throws Error when the code is malformed or does not decode to exactly `pixels` pixels.
std::vector<std::uint8_t> rle_decode_rgb8(const std::vector<std::uint8_t>& code, std::size_t pixels);

}  // namespace pvr
