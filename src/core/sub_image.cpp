#include "pvr/core/sub_image.hpp"

namespace pvr {
namespace {

PixelRect bounding(const PixelRect& a, const PixelRect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

// out (covering out_rect) = src over out, for src's pixels; `src_in_front` picks the order.
void blend(const SubImage& src, const PixelRect& out_rect, Image& out, bool src_in_front) {
  for (int y = src.rect.y0; y < src.rect.y1; ++y) {
    for (int x = src.rect.x0; x < src.rect.x1; ++x) {
      const Pixel& s = src.pixels.at(x - src.rect.x0, y - src.rect.y0);
      Pixel& d = out.at(x - out_rect.x0, y - out_rect.y0);
      d = src_in_front ? over(s, d) : over(d, s);
    }
  }
}

}  // namespace

SubImage composite_over(const SubImage& front, const SubImage& back) {
  SubImage out;
  out.rect = bounding(front.rect, back.rect);
  out.pixels = Image(out.rect.width(), out.rect.height());
  blend(front, out.rect, out.pixels, true);
  blend(back, out.rect, out.pixels, false);
  return out;
}

SubImage crop(const SubImage& part, const PixelRect& rect) {
  SubImage out;
  const PixelRect r = part.rect.intersect(rect);
  if (r.empty()) return out;
  out.rect = r;
  out.pixels = Image(r.width(), r.height());
  for (int y = r.y0; y < r.y1; ++y) {
    const Pixel* row = &part.pixels.at(r.x0 - part.rect.x0, y - part.rect.y0);
    std::copy(row, row + r.width(), &out.pixels.at(0, y - r.y0));
  }
  return out;
}

void paste(const SubImage& part, Image& full) { blend(part, PixelRect{0, 0, full.width(), full.height()}, full, true); }

}  // namespace pvr
