#include "pvr/core/error.hpp"

namespace pvr {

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
