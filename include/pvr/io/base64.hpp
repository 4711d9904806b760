#pragma once
// Base64 as VTK XML files carry it: several encoded runs may follow one another
// (a compressed array's header and its blocks are encoded apart), so a padded
// quartet ends a run and decoding goes on with the next; whitespace is skipped.
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace pvr {

struct Base64Failure {
  std::size_t at = 0;  // offset in the text of the first character that is not base64
};

// Decodes up to `max_bytes` bytes (stops once that many are out); a character
// outside the alphabet (or a stray '=') is a failure at its offset.
std::vector<std::uint8_t> decode_base64(std::string_view text, std::size_t max_bytes,
                                        std::optional<Base64Failure>& failure);

}  // namespace pvr
