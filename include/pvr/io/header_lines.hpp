#pragma once
// Line-by-line reading of the text header in front of a binary payload
// (NRRD, MetaImage, legacy VTK, SLC), with line numbers and byte offsets for
// error messages and for finding where the payload starts.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "pvr/core/error.hpp"
#include "pvr/core/strings.hpp"

namespace pvr {

class HeaderLines {
 public:
  HeaderLines(const std::vector<std::uint8_t>& bytes, std::string file, std::uint64_t start = 0)
      : bytes_(bytes), file_(std::move(file)), offset_(start) {}

  // Next line without its "\n" or "\r\n"; false at end of data.
  bool next(std::string& line);
  std::size_t line_number() const { return line_; }
  std::uint64_t offset() const { return offset_; }  // first byte after the last line read
  const std::string& file() const { return file_; }

  InputError error(const std::string& what) const { return input_error_at_line(file_, line_, what); }

  // Whitespace-separated fields of a line.
  static std::vector<std::string> fields(const std::string& line);
  // Number parsing that names the line and the field on failure.
  long long to_integer(const std::string& token, const std::string& what) const;
  double to_real(const std::string& token, const std::string& what) const;
  // Three sizes in 1..2^24, or three positive spacings, from fields[first..first+2].
  glm::ivec3 to_dims(const std::vector<std::string>& fields, std::size_t first, const std::string& what) const;
  glm::dvec3 to_spacing(const std::vector<std::string>& fields, std::size_t first, const std::string& what) const;

 private:
  const std::vector<std::uint8_t>& bytes_;
  std::string file_;
  std::uint64_t offset_;
  std::size_t line_ = 0;
};

// Directory part of a path ("" for none), for resolving detached data files.
std::string directory_of(const std::string& path);
std::string join_path(const std::string& dir, const std::string& name);

}  // namespace pvr
