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

// A broken invariant of PVR's own: a bug, never the input's fault. The programs
// report it as "internal error" with exit code 1, apart from InputError's 2.
class InternalError : public Error {
 public:
  using Error::Error;
};
[[noreturn]] void throw_internal_error(const char* file, int line, const std::string& what);

// Checks an invariant: PVR_CHECK(best >= 0, "greedy-cuts: no triangle fits inside a polygon").
#define PVR_CHECK(condition, what)                                             \
  do {                                                                         \
    if (!(condition)) ::pvr::throw_internal_error(__FILE__, __LINE__, (what)); \
  } while (false)

// "FILE: line N: WHAT", on one line (control characters escaped)
InputError input_error_at_line(const std::string& file, std::size_t line, const std::string& what);
// "FILE: offset N: WHAT"
InputError input_error_at_offset(const std::string& file, std::uint64_t offset, const std::string& what);
// "FILE: WHAT"
InputError input_error(const std::string& file, const std::string& what);

}  // namespace pvr
