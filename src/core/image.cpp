#include "pvr/core/image.hpp"

namespace pvr {

std::vector<std::uint8_t> Image::to_rgb8() const {
  std::vector<std::uint8_t> out(pixels_.size() * 3);
  for (std::size_t i = 0; i < pixels_.size(); ++i) {
    out[3 * i + 0] = to_unorm8(pixels_[i].r);
    out[3 * i + 1] = to_unorm8(pixels_[i].g);
    out[3 * i + 2] = to_unorm8(pixels_[i].b);
  }
  return out;
}

}  // namespace pvr
