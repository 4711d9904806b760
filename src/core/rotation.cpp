#include "pvr/core/rotation.hpp"

#include <glm/geometric.hpp>

#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"

namespace pvr {
namespace {

std::vector<double> parse_numbers(const std::string& text, char separator, const std::string& what) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const auto sep = text.find(separator, start);
    const std::string part = text.substr(start, sep == std::string::npos ? std::string::npos : sep - start);
    const auto v = parse_finite_real(part);
    if (!v) throw InputError(what + ": expected a number, found '" + part + "' in '" + text + "'");
    out.push_back(*v);
    if (sep == std::string::npos) break;
    start = sep + 1;
  }
  return out;
}

}  // namespace

std::vector<double> Rotation::angles() const {
  std::vector<double> out;
  for (int i = 0; i < frames; ++i) out.push_back(start_degrees + (end_degrees - start_degrees) * i / frames);
  return out;
}

Rotation parse_rotation(const std::string& axis, const std::string& range) {
  Rotation r;
  const auto a = parse_vector3(axis);
  if (!a) throw InputError("rotation axis: expected X,Y,Z, found '" + axis + "'");
  r.axis = *a;
  if (glm::length(r.axis) == 0.0) throw InputError("rotation axis: must not be 0,0,0");
  const auto colon = range.find(':');
  if (colon == std::string::npos) throw InputError("rotation range: expected S,E:N, found '" + range + "'");
  const auto se = parse_numbers(range.substr(0, colon), ',', "rotation range");
  if (se.size() != 2) throw InputError("rotation range: expected S,E:N, found '" + range + "'");
  const std::string n = range.substr(colon + 1);
  const long long frames = parse_integer(n).value_or(0);
  if (frames < 1 || frames > 1000000) {
    throw InputError("rotation range: frame count N must be an integer in 1..1000000, found '" + n + "'");
  }
  r.start_degrees = se[0];
  r.end_degrees = se[1];
  r.frames = int(frames);
  return r;
}

}  // namespace pvr
