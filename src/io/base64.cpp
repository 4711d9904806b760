#include "pvr/io/base64.hpp"

#include <array>

namespace pvr {
namespace {

constexpr std::array<int, 256> kValues = [] {
  std::array<int, 256> v{};
  v.fill(-1);
  const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  for (int i = 0; i < 64; ++i) v[static_cast<unsigned char>(alphabet[i])] = i;
  return v;
}();

}  // namespace

std::vector<std::uint8_t> decode_base64(std::string_view text, std::size_t max_bytes,
                                        std::optional<Base64Failure>& failure) {
  std::vector<std::uint8_t> out;
  out.reserve(std::min(max_bytes, text.size() / 4 * 3 + 3));
  int quartet[4];
  std::size_t quartet_start[4];
  int n = 0, padding = 0;
  for (std::size_t i = 0; i < text.size() && out.size() < max_bytes; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (kValues[c] >= 0 && n == 0 && padding == 0 && i + 4 <= text.size() && out.size() + 3 <= max_bytes) {
      // The common case: a whole quartet of alphabet characters.
      const int b = kValues[static_cast<unsigned char>(text[i + 1])],
                cc = kValues[static_cast<unsigned char>(text[i + 2])],
                d = kValues[static_cast<unsigned char>(text[i + 3])];
      if ((b | cc | d) >= 0) {
        const std::uint32_t bits =
            std::uint32_t(kValues[c]) << 18 | std::uint32_t(b) << 12 | std::uint32_t(cc) << 6 | std::uint32_t(d);
        out.push_back(std::uint8_t(bits >> 16)), out.push_back(std::uint8_t(bits >> 8)),
            out.push_back(std::uint8_t(bits));
        i += 3;
        continue;
      }
    }
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t' || c == '\v' || c == '\f') continue;
    if (c == '=') {
      // '=' pads the last one or two places of a quartet holding at least two characters.
      if (n < 2) {
        failure = Base64Failure{i};
        return out;
      }
      quartet_start[n] = i;
      quartet[n++] = 0;
      ++padding;
    } else {
      const int v = kValues[c];
      if (v < 0 || padding > 0) {
        failure = Base64Failure{i};
        return out;
      }
      quartet_start[n] = i;
      quartet[n++] = v;
    }
    if (n == 4) {
      const std::uint32_t bits = std::uint32_t(quartet[0]) << 18 | std::uint32_t(quartet[1]) << 12 |
                                 std::uint32_t(quartet[2]) << 6 | std::uint32_t(quartet[3]);
      const int bytes = 3 - padding;
      for (int b = 0; b < bytes && out.size() < max_bytes; ++b) out.push_back(std::uint8_t(bits >> (16 - 8 * b)));
      n = 0, padding = 0;
    }
  }
  if (n != 0 && out.size() < max_bytes) failure = Base64Failure{quartet_start[0]};  // an unfinished quartet
  return out;
}

}  // namespace pvr
