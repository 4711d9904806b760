#include "pvr/io/text_tokens.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>

#include "pvr/core/number_parsing.hpp"

namespace pvr {

TextTokens::TextTokens(const std::vector<std::uint8_t>& bytes, std::string file, Places places, bool hash_comments,
                       std::size_t start, std::size_t line)
    : bytes_(bytes), file_(std::move(file)), places_(places), hash_comments_(hash_comments), at_(start), line_(line) {}

void TextTokens::skip_blanks() {
  while (at_ < bytes_.size()) {
    const char c = char(bytes_[at_]);
    if (hash_comments_ && c == '#') {
      while (at_ < bytes_.size() && bytes_[at_] != '\n') ++at_;
    } else if (c == '\n') {
      ++line_, ++at_;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++at_;
    } else {
      break;
    }
  }
}

bool TextTokens::next(std::string& token) {
  token.clear();
  skip_blanks();
  token_start_ = at_;
  while (at_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[at_])) && token.size() <= most_) {
    token += char(bytes_[at_++]);
  }
  return !token.empty();
}

std::string TextTokens::expect(const std::string& what) {
  std::string t;
  if (!next(t))
    throw error(places_ == Places::Lines ? "the file ends; expected " + what : "truncated: expected " + what);
  if (t.size() > most_) throw error("expected " + what + ", found garbage");
  return t;
}

long long TextTokens::integer(const std::string& what, long long lo, long long hi) {
  const std::string t = expect(what);
  const auto v = parse_integer(t);
  if (!v || *v < lo || *v > hi) throw error("expected " + what + ", found '" + t.substr(0, 40) + "'");
  return *v;
}

double TextTokens::real(const std::string& what) {
  const std::string t = expect(what);
  const auto v = parse_finite_real(t);
  if (!v) throw error("expected " + what + " (a finite number), found '" + t.substr(0, 40) + "'");
  return *v;
}

void TextTokens::expect_literal(const std::string& literal) {
  skip_blanks();
  token_start_ = at_;
  if (bytes_.size() - at_ < literal.size() || std::memcmp(&bytes_[at_], literal.data(), literal.size()) != 0) {
    throw error("expected '" + literal + "'");
  }
  at_ += literal.size();
}

void TextTokens::skip_line() {
  while (at_ < bytes_.size() && bytes_[at_] != '\n') ++at_;
  if (at_ < bytes_.size()) ++at_, ++line_;
}

void TextTokens::skip(std::uint64_t n, const std::string& what) {
  if (bytes_.size() - at_ < n) {
    throw input_error_at_offset(file_, at_,
                                "truncated: expected " + std::to_string(n) + " bytes of " + what + ", found " +
                                    std::to_string(bytes_.size() - at_));
  }
  at_ += std::size_t(n);
}

InputError TextTokens::error(const std::string& what) const {
  if (places_ == Places::Lines) return input_error_at_line(file_, line_, what);
  return input_error_at_offset(file_, token_start_, what);
}

}  // namespace pvr
