#pragma once
// Image sizes: the largest side any part of PVR renders, sends or accepts, and
// the one parser of "WxH" (--size) and "X,Y" (pvrsh's -imagesz).
#include <string>

namespace pvr {

inline constexpr int kMaxImageSide = 16384;
// What a rendered image holds a pixel: premultiplied float RGBA, and its 8-bit copy to write.
inline constexpr double kImageBytesPerPixel = 16.0 + 4.0;

struct ImageSize {
  int width = 0, height = 0;
};

// Two integers in 1..kMaxImageSide separated by x, X or a comma; throws
// InputError "WHAT: expected WxH (or X,Y) with integers in 1..16384 but got "TEXT"",
// or require_image_memory's.
ImageSize parse_image_size(const std::string& text, const std::string& what);
// Throws InputError naming `what` unless both sides are in 1..kMaxImageSide.
void check_image_size(int width, int height, const std::string& what);
// Throws InputError "WHAT WxH: the image: needs ..." when the image passes --max-memory.
void require_image_memory(int width, int height, const std::string& what);

}  // namespace pvr
