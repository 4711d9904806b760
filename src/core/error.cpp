#include "pvr/core/error.hpp"

namespace pvr {

void throw_internal_error(const char* file, int line, const std::string& what) {
  std::string where = file;
  if (const auto src = where.rfind("/src/"); src != std::string::npos) where = where.substr(src + 1);
  throw InternalError("internal error at " + where + ":" + std::to_string(line) + ": " + what);
}

InputError input_error_at_line(const std::string& file, std::size_t line, const std::string& what) {
  return InputError(file + ": line " + std::to_string(line) + ": " + what);
}

InputError input_error_at_offset(const std::string& file, std::uint64_t offset, const std::string& what) {
  return InputError(file + ": offset " + std::to_string(offset) + ": " + what);
}

InputError input_error(const std::string& file, const std::string& what) {
  return InputError(file + ": " + what);
}

}  // namespace pvr
