#pragma once
// A float RGBA image with colours premultiplied by alpha; row 0 is the top.
#include <cstdint>
#include <vector>

#include "pvr/core/optical_model.hpp"

namespace pvr {

using Pixel = PremultipliedRgba<float>;

class Image {
 public:
  Image() = default;
  Image(int width, int height) : width_(width), height_(height), pixels_(std::size_t(width) * height) {}

  int width() const { return width_; }
  int height() const { return height_; }
  Pixel& at(int x, int y) { return pixels_[std::size_t(y) * width_ + x]; }
  const Pixel& at(int x, int y) const { return pixels_[std::size_t(y) * width_ + x]; }
  const std::vector<Pixel>& pixels() const { return pixels_; }
  std::vector<Pixel>& pixels() { return pixels_; }

  // RGB8 over a black background (premultiplied colour is already "over black"),
  // rounded to nearest, row-major, 3 bytes a pixel.
  std::vector<std::uint8_t> to_rgb8() const;

 private:
  int width_ = 0, height_ = 0;
  std::vector<Pixel> pixels_;
};

inline std::uint8_t to_unorm8(float v) {
  v = v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v);
  return std::uint8_t(v * 255.0f + 0.5f);
}

}  // namespace pvr
