#include "pvr/core/number_parsing.hpp"

#include <cctype>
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

std::optional<glm::dvec3> parse_vector3(std::string_view text) {
  glm::dvec3 out;
  for (int i = 0; i < 3; ++i) {
    const auto comma = text.find(',');
    if ((comma == std::string_view::npos) != (i == 2)) return std::nullopt;  // exactly two commas
    std::string_view part = text.substr(0, comma);
    while (!part.empty() && std::isspace(static_cast<unsigned char>(part.front()))) part.remove_prefix(1);
    while (!part.empty() && std::isspace(static_cast<unsigned char>(part.back()))) part.remove_suffix(1);
    const auto v = parse_finite_real(part);
    if (!v) return std::nullopt;
    out[i] = *v;
    if (comma != std::string_view::npos) text.remove_prefix(comma + 1);
  }
  return out;
}

std::string format_real(double v) {
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, v);
  return ec == std::errc() ? std::string(text, end) : std::string("?");
}

}  // namespace pvr
