#pragma once
// Whitespace-separated tokens of a file's bytes: a text file, or a text header
// in front of binary data (SLC, legacy VTK's BINARY arrays). Each token is
// known by its line and byte offset, and a refusal names whichever the format's
// messages use (text files their lines, mixed files their offsets).
#include <cstdint>
#include <string>
#include <vector>

#include "pvr/core/error.hpp"

namespace pvr {

class TextTokens {
 public:
  enum class Places { Lines, Offsets };  // how refusals name where they are

  // `hash_comments`: a '#' starts a comment to the end of its line.
  TextTokens(const std::vector<std::uint8_t>& bytes, std::string file, Places places, bool hash_comments,
             std::size_t start = 0, std::size_t line = 1);
  // Tokens longer than this are refused as garbage ("expected WHAT, found garbage"):
  // in a header before binary data, nothing longer is a field.
  void limit_token_length(std::size_t most) { most_ = most; }

  // The next token into `token`; false at the end of the bytes.
  bool next(std::string& token);
  // The next token, refused at the end: "the file ends; expected WHAT" (lines)
  // or "truncated: expected WHAT" (offsets).
  std::string expect(const std::string& what);
  // The next token as an integer in [lo, hi], or a finite real: "expected WHAT, found 'x'".
  long long integer(const std::string& what, long long lo = -(1ll << 62), long long hi = 1ll << 62);
  double real(const std::string& what);
  // Binary data follows a marker ("X" in SLC) directly: it is matched byte for byte, blanks before it skipped.
  void expect_literal(const std::string& literal);
  // The rest of the line (legacy VTK's keywords end their lines; binary arrays start on the next one).
  void skip_line();
  // n bytes of binary data: "truncated: expected N bytes of WHAT, found M".
  void skip(std::uint64_t n, const std::string& what);

  // A refusal at the last token (its line, or its offset).
  InputError error(const std::string& what) const;
  std::size_t offset() const { return at_; }
  std::uint64_t remaining() const { return bytes_.size() - std::min<std::size_t>(at_, bytes_.size()); }
  void seek(std::size_t at) { at_ = at; }
  std::size_t line() const { return line_; }
  const std::string& file() const { return file_; }

 private:
  void skip_blanks();

  const std::vector<std::uint8_t>& bytes_;
  std::string file_;
  Places places_;
  bool hash_comments_;
  std::size_t at_, line_, token_start_ = 0;
  std::size_t most_ = std::size_t(-1);
};

}  // namespace pvr
