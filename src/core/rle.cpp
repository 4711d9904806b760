#include "pvr/core/rle.hpp"

#include <cstring>

#include "pvr/core/error.hpp"

namespace pvr {
namespace {

bool same_pixel(const std::uint8_t* a, const std::uint8_t* b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; }

}  // namespace

std::vector<std::uint8_t> rle_encode_rgb8(const std::vector<std::uint8_t>& rgb) {
  if (rgb.size() % 3 != 0) throw Error("rle: RGB8 data must be a whole number of pixels");
  const std::size_t n = rgb.size() / 3;
  const std::uint8_t* p = rgb.data();
  std::vector<std::uint8_t> out;
  out.reserve(rgb.size() / 4 + 16);
  std::size_t i = 0;
  while (i < n) {
    std::size_t run = 1;
    while (i + run < n && run < 129 && same_pixel(p + 3 * (i + run), p + 3 * i)) ++run;
    if (run >= 2) {
      out.push_back(std::uint8_t(run + 126));
      out.insert(out.end(), p + 3 * i, p + 3 * i + 3);
      i += run;
      continue;
    }
    // Literals until a run of two starts (or 128 literals).
    std::size_t lit = 1;
    while (i + lit < n && lit < 128 && !(i + lit + 1 < n && same_pixel(p + 3 * (i + lit), p + 3 * (i + lit + 1))))
      ++lit;
    out.push_back(std::uint8_t(lit - 1));
    out.insert(out.end(), p + 3 * i, p + 3 * (i + lit));
    i += lit;
  }
  return out;
}

std::vector<std::uint8_t> rle_decode_rgb8(const std::vector<std::uint8_t>& code, std::size_t pixels) {
  std::vector<std::uint8_t> out;
  out.reserve(pixels * 3);
  std::size_t i = 0;
  while (i < code.size()) {
    const std::uint8_t c = code[i++];
    const std::size_t count = c < 128 ? std::size_t(c) + 1 : std::size_t(c) - 126;
    const std::size_t need = c < 128 ? 3 * count : 3;
    if (code.size() - i < need) throw Error("rle: code ends inside a run at byte " + std::to_string(i - 1));
    if (out.size() / 3 + count > pixels)
      throw Error("rle: code decodes to more than " + std::to_string(pixels) + " pixels");
    if (c < 128) {
      out.insert(out.end(), code.begin() + std::ptrdiff_t(i), code.begin() + std::ptrdiff_t(i + need));
    } else {
      for (std::size_t k = 0; k < count; ++k)
        out.insert(out.end(), code.begin() + std::ptrdiff_t(i), code.begin() + std::ptrdiff_t(i + 3));
    }
    i += need;
  }
  if (out.size() != pixels * 3) {
    throw Error("rle: code decodes to " + std::to_string(out.size() / 3) + " pixels, expected " +
                std::to_string(pixels));
  }
  return out;
}

}  // namespace pvr
