#pragma once
// Where frame N of an animation goes: a printf-style pattern (`--out f%03d.png`).
#include <optional>
#include <string>

namespace pvr {

// printf-style frame pattern with at most one integer conversion (%d, %03d, %i);
// "%%" is a literal percent. Throws InputError for anything else.
std::string format_frame_path(const std::string& pattern, int frame);
// A '%' conversion of a pattern: where it is ([begin, end)) and whether it is
// an integer one (%d, %03d, %i: flags, a width, d or i, at most 6 characters).
struct FrameConversion {
  std::size_t begin = 0, end = 0;
  bool integer = false;
};
// The next conversion at or after `from` ("%%" is a literal percent); nullopt when there is none.
std::optional<FrameConversion> next_frame_conversion(const std::string& pattern, std::size_t from = 0);
void validate_frame_pattern(const std::string& pattern, int frames);

}  // namespace pvr
