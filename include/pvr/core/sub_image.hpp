#pragma once
// A piece of a frame: the premultiplied RGBA pixels of a screen rectangle.
// Sub-images travel from rendering to compositing ranks; only the footprint
// of a sub-volume is ever sent.
#include "pvr/core/image.hpp"

namespace pvr {

struct SubImage {
  PixelRect rect;
  Image pixels;  // rect.width() x rect.height()
};

// front over back; the result covers the smallest rectangle holding both.
SubImage composite_over(const SubImage& front, const SubImage& back);
// The part of a sub-image inside `rect` (an empty rectangle when they miss).
SubImage crop(const SubImage& part, const PixelRect& rect);
// Writes a sub-image into a full image (over what is there: nothing, normally).
void paste(const SubImage& part, Image& full);

}  // namespace pvr
