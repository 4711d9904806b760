#include "pvr/core/frame_path.hpp"

#include <cctype>
#include <cstdio>

#include "pvr/core/error.hpp"

namespace pvr {

std::optional<FrameConversion> next_frame_conversion(const std::string& pattern, std::size_t from) {
  for (std::size_t i = from; i < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < pattern.size() && (pattern[j] == '0' || pattern[j] == '-' || pattern[j] == '+' || pattern[j] == ' '))
      ++j;
    while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
    const bool integer = j < pattern.size() && (pattern[j] == 'd' || pattern[j] == 'i') && j - i <= 6;
    return FrameConversion{i, integer ? j + 1 : j, integer};
  }
  return std::nullopt;
}

void validate_frame_pattern(const std::string& pattern, int frames) {
  if (pattern.empty()) throw InputError("--out: empty output pattern");
  int conversions = 0;
  for (auto c = next_frame_conversion(pattern); c; c = next_frame_conversion(pattern, c->end)) {
    if (!c->integer) {
      throw InputError("--out '" + pattern + "': only one integer conversion such as %d or %03d is allowed");
    }
    ++conversions;
  }
  if (conversions > 1) throw InputError("--out '" + pattern + "': more than one frame-number conversion");
  if (conversions == 0 && frames > 1) {
    throw InputError("--out '" + pattern + "': " + std::to_string(frames) +
                     " frames need a frame-number conversion such as f%03d.png");
  }
}

std::string format_frame_path(const std::string& pattern, int frame) {
  validate_frame_pattern(pattern, 1);
  char buffer[4096];
  // The pattern was checked to hold at most one integer conversion.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
  const int n = std::snprintf(buffer, sizeof buffer, pattern.c_str(), frame);
#pragma GCC diagnostic pop
  if (n < 0 || std::size_t(n) >= sizeof buffer) throw InputError("--out: output path too long");
  return buffer;
}

}  // namespace pvr
