#pragma once
// A float RGBA image with colours premultiplied by alpha; row 0 is the top.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "pvr/core/optical_model.hpp"

namespace pvr {

using Pixel = PremultipliedRgba<float>;

// A rectangle of pixels, [x0, x1) x [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 > x0 ? x1 - x0 : 0; }
  int height() const { return y1 > y0 ? y1 - y0 : 0; }
  bool empty() const { return width() == 0 || height() == 0; }
  PixelRect intersect(const PixelRect& o) const {
    return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
  }
};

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
