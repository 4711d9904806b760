#include "pvr/core/number_parsing.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace pvr {

std::optional<double> parse_finite_real(std::string_view token) {
  if (token.empty()) return std::nullopt;
  // strtod accepts every C spelling (1e5, .5, +2); the whole token must be used.
  const std::string s(token);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> parse_integer(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  long long v = 0;
  auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (token.empty() || ec != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return v;
}

std::string format_real(double v) {
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, v);
  return ec == std::errc() ? std::string(text, end) : std::string("?");
}

}  // namespace pvr
