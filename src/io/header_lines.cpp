#include "pvr/io/header_lines.hpp"

#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>

#include "pvr/core/number_parsing.hpp"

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
  const auto v = parse_integer(token);
  if (!v) throw error("expected an integer for " + what + ", found '" + token + "'");
  return *v;
}

double HeaderLines::to_real(const std::string& token, const std::string& what) const {
  const auto v = parse_finite_real(token);
  if (!v) throw error("expected a finite number for " + what + ", found '" + token + "'");
  return *v;
}

glm::ivec3 HeaderLines::to_dims(const std::vector<std::string>& f, std::size_t first, const std::string& what) const {
  glm::ivec3 d;
  for (int a = 0; a < 3; ++a) {
    const long long v = to_integer(f.at(first + a), what);
    if (v <= 0 || v > (1 << 24)) throw error(what + " " + f[first + a] + " is out of range, expected a positive size");
    d[a] = int(v);
  }
  return d;
}

glm::dvec3 HeaderLines::to_spacing(const std::vector<std::string>& f, std::size_t first,
                                   const std::string& what) const {
  glm::dvec3 s;
  for (int a = 0; a < 3; ++a) {
    s[a] = to_real(f.at(first + a), what);
    if (!(s[a] > 0)) throw error(what + " must be positive, found " + f[first + a]);
    // Subnormal spacings have no finite reciprocal: the renderer divides by them.
    if (!std::isnormal(s[a]) || !std::isfinite(1.0 / s[a])) {
      throw error(what + " " + f[first + a] + " is too small, expected at least " +
                  format_real(std::numeric_limits<double>::min()));
    }
  }
  return s;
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
