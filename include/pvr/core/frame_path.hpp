#pragma once
// Where frame N of an animation goes: a printf-style pattern (`--out f%03d.png`).
#include <string>

namespace pvr {

// printf-style frame pattern with at most one integer conversion (%d, %03d, %i);
// "%%" is a literal percent. Throws InputError for anything else.
std::string format_frame_path(const std::string& pattern, int frame);
void validate_frame_pattern(const std::string& pattern, int frames);

}  // namespace pvr
