#pragma once
// Small string helpers every module uses: headers, arguments, protocol tokens.
#include <string>
#include <vector>

namespace pvr {

// The pieces of `text` between separators ("a:b:" gives "a", "b", "").
std::vector<std::string> split(const std::string& text, char separator);

// Lower-cased copy, and copy with surrounding whitespace removed.
std::string to_lower(std::string s);
std::string trim(const std::string& s);

}  // namespace pvr
