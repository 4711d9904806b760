#pragma once
// Errors PVR reports to users. Bad input always names where it was found
// (file plus line or byte offset) and what was expected there.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace pvr {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input data or arguments: the message is a complete, one-line sentence.
class InputError : public Error {
 public:
  using Error::Error;
};

// "FILE: line N: WHAT"
InputError input_error_at_line(const std::string& file, std::size_t line, const std::string& what);
// "FILE: offset N: WHAT"
InputError input_error_at_offset(const std::string& file, std::uint64_t offset, const std::string& what);
// "FILE: WHAT"
InputError input_error(const std::string& file, const std::string& what);

}  // namespace pvr
