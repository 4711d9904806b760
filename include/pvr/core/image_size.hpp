#pragma once
// Image sizes: the largest side any part of PVR renders, sends or accepts, and
// the one parser of "WxH" (--size) and "X,Y" (pvrsh's -imagesz).
#include <string>

namespace pvr {

inline constexpr int kMaxImageSide = 16384;

struct ImageSize {
  int width = 0, height = 0;
};

// Two integers in 1..kMaxImageSide separated by x, X or a comma; throws
// InputError "WHAT: expected WxH (or X,Y) with integers in 1..16384 but got "TEXT"".
ImageSize parse_image_size(const std::string& text, const std::string& what);
// Throws InputError naming `what` unless both sides are in 1..kMaxImageSide.
void check_image_size(int width, int height, const std::string& what);

}  // namespace pvr
