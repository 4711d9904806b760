#include "pvr/core/image_size.hpp"

#include <cstdio>

#include "pvr/core/error.hpp"
#include "pvr/core/memory_limit.hpp"

namespace pvr {
namespace {

bool side_ok(int side) { return side >= 1 && side <= kMaxImageSide; }

}  // namespace

ImageSize parse_image_size(const std::string& text, const std::string& what) {
  ImageSize s;
  char sep = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &s.width, &sep, &s.height, &extra) != 3 ||
      (sep != 'x' && sep != 'X' && sep != ',') || !side_ok(s.width) || !side_ok(s.height)) {
    throw InputError(what + ": expected " + (what == "--size" ? "WxH" : "X,Y") + " with integers in 1.." +
                     std::to_string(kMaxImageSide) + " but got \"" + text + "\"");
  }
  require_image_memory(s.width, s.height, what);
  return s;
}

void check_image_size(int width, int height, const std::string& what) {
  if (!side_ok(width) || !side_ok(height)) {
    throw InputError(what + ": width and height must be in 1.." + std::to_string(kMaxImageSide) + ", found " +
                     std::to_string(width) + "x" + std::to_string(height));
  }
  require_image_memory(width, height, what);
}

void require_image_memory(int width, int height, const std::string& what) {
  require_memory(double(width) * height * kImageBytesPerPixel,
                 what + " " + std::to_string(width) + "x" + std::to_string(height) + ": the image");
}

}  // namespace pvr
