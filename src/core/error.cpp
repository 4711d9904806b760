#include "pvr/core/error.hpp"

namespace pvr {

void throw_internal_error(const char* file, int line, const std::string& what) {
  std::string where = file;
  if (const auto src = where.rfind("/src/"); src != std::string::npos) where = where.substr(src + 1);
  throw InternalError("internal error at " + where + ":" + std::to_string(line) + ": " + what);
}

namespace {

// A message as one line: control characters (a newline in a path, or in the text
// a message quotes from a file) written as escapes.
std::string one_line(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (static_cast<unsigned char>(c) < 0x20)
      out += "\\x" + std::string(1, "0123456789abcdef"[(c >> 4) & 15]) + "0123456789abcdef"[c & 15];
    else out += c;
  }
  return out;
}

}  // namespace

InputError input_error_at_line(const std::string& file, std::size_t line, const std::string& what) {
  return InputError(one_line(file + ": line " + std::to_string(line) + ": " + what));
}

InputError input_error_at_offset(const std::string& file, std::uint64_t offset, const std::string& what) {
  return InputError(one_line(file + ": offset " + std::to_string(offset) + ": " + what));
}

InputError input_error(const std::string& file, const std::string& what) {
  return InputError(one_line(file + ": " + what));
}

}  // namespace pvr
