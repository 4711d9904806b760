#include "pvr/io/header_lines.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

namespace pvr {

bool HeaderLines::next(std::string& line) {
  if (offset_ >= bytes_.size()) return false;
  line.clear();
  while (offset_ < bytes_.size() && bytes_[offset_] != '\n') line.push_back(char(bytes_[offset_++]));
  if (offset_ < bytes_.size()) ++offset_;  // the '\n'
  if (!line.empty() && line.back() == '\r') line.pop_back();
  ++line_;
  return true;
}

std::vector<std::string> HeaderLines::fields(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

long long HeaderLines::to_integer(const std::string& token, const std::string& what) const {
  long long v = 0;
  auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || end != token.data() + token.size()) {
    throw error("expected an integer for " + what + ", found '" + token + "'");
  }
  return v;
}

double HeaderLines::to_real(const std::string& token, const std::string& what) const {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(token, &used);
  } catch (...) {
    used = 0;
  }
  if (used != token.size() || token.empty() || !std::isfinite(v)) {
    throw error("expected a finite number for " + what + ", found '" + token + "'");
  }
  return v;
}

std::string to_lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

std::string join_path(const std::string& dir, const std::string& name) {
  if (dir.empty() || (!name.empty() && name.front() == '/')) return name;
  return dir + "/" + name;
}

}  // namespace pvr
