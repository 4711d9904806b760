#include "pvr/tin/tin_features.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <unordered_set>

#include "grid_predicates.hpp"
#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"

namespace pvr {
namespace {

using tin_detail::cross;
using tin_detail::orientation;

bool strictly_inside_segment(glm::ivec2 a, glm::ivec2 b, glm::ivec2 q) {
  return cross(a, b, q) == 0 && q != a && q != b && std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= q.y && q.y <= std::max(a.y, b.y);
}

// Appended, not a chain of operator+ from a literal: on that chain GCC 12 warns, falsely, of an
// overlapping memcpy (-Wrestrict).
std::string point_text(glm::ivec2 p) {
  std::string text = "(";
  text += std::to_string(p.x);
  text += ", ";
  text += std::to_string(p.y);
  text += ")";
  return text;
}

// A point of the plane lies in some grid triangle whose three samples are valid
// (squares split by their (x, y)-(x+1, y+1) diagonal), closed, with a hair of slack.
bool in_valid_domain(const HeightField& dem, double x, double y) {
  const int cx = int(std::floor(x)), cy = int(std::floor(y));
  for (int sy = cy - 1; sy <= cy; ++sy)
    for (int sx = cx - 1; sx <= cx; ++sx) {
      const double u = x - sx, v = y - sy;
      constexpr double e = 1e-9;
      if (u < -e || v < -e || u > 1 + e || v > 1 + e) continue;
      if (u >= v - e && dem.grid_triangle_valid(sx, sy, true)) return true;
      if (v >= u - e && dem.grid_triangle_valid(sx, sy, false)) return true;
    }
  return false;
}

}  // namespace

TinFeatures read_tin_features(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, expected a feature file");
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the feature file");
  TinFeatures f;
  f.source = path;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string kind;
    if (!(words >> kind)) continue;
    std::vector<int> values;
    std::string token;
    while (words >> token) {
      const auto v = parse_integer(token);
      if (!v || *v < 0 || *v > 1 << 30) {
        throw InputError(path + ":" + std::to_string(number) +
                         ": expected a non-negative integer grid coordinate, found '" + token + "'");
      }
      values.push_back(int(*v));
    }
    if (kind == "point") {
      if (values.size() != 2) throw InputError(path + ":" + std::to_string(number) + ": 'point' takes COLUMN ROW");
      f.points.emplace_back(values[0], values[1]);
      f.point_lines.push_back(number);
    } else if (kind == "line") {
      if (values.size() < 4 || values.size() % 2) {
        throw InputError(path + ":" + std::to_string(number) + ": 'line' takes two or more COLUMN ROW pairs");
      }
      for (std::size_t i = 2; i + 1 < values.size(); i += 2) {
        const glm::ivec2 a(values[i - 2], values[i - 1]), b(values[i], values[i + 1]);
        if (a == b)
          throw InputError(path + ":" + std::to_string(number) + ": a line repeats the point " + point_text(a));
        f.edges.emplace_back(a, b);
        f.edge_lines.push_back(number);
      }
    } else {
      throw InputError(path + ":" + std::to_string(number) + ": unknown feature '" + kind +
                       "', expected point or line");
    }
  }
  return f;
}

void validate_tin_features(const TinFeatures& f, const HeightField& dem) {
  // "FILE:LINE: " of a feature read from a file.
  const auto where = [&](const std::vector<int>& lines, std::size_t i) {
    std::string text = f.source;  // appended: see point_text
    if (text.empty()) return text;
    if (i < lines.size()) {
      text += ':';
      text += std::to_string(lines[i]);
    }
    text += ": ";
    return text;
  };
  const auto check_point = [&](glm::ivec2 p, const std::string& what, const std::string& at) {
    if (p.x < 0 || p.y < 0 || p.x >= dem.width || p.y >= dem.height) {
      throw InputError(at + what + " " + point_text(p) + " lies outside the " + std::to_string(dem.width) + "x" +
                       std::to_string(dem.height) + " grid of " + dem.description);
    }
    if (!dem.is_valid(p.x, p.y))
      throw InputError(at + what + " " + point_text(p) + " is a NODATA sample of " + dem.description);
  };
  for (std::size_t i = 0; i < f.points.size(); ++i) check_point(f.points[i], "point feature", where(f.point_lines, i));
  for (std::size_t e = 0; e < f.edges.size(); ++e) {
    const auto [a, b] = f.edges[e];
    const std::string at = where(f.edge_lines, e);
    check_point(a, "edge feature end", at);
    check_point(b, "edge feature end", at);
    const double length = glm::length(glm::dvec2(b - a));
    const int samples = int(std::ceil(length * 4)) + 1;
    for (int s = 0; s <= samples; ++s) {
      const double t = double(s) / samples;
      const double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
      if (!in_valid_domain(dem, x, y)) {
        throw InputError(at + "edge feature " + point_text(a) + "-" + point_text(b) + " crosses NODATA near (" +
                         std::to_string(x) + ", " + std::to_string(y) + ")");
      }
    }
  }
  for (std::size_t i = 0; i < f.edges.size(); ++i)
    for (std::size_t j = i + 1; j < f.edges.size(); ++j) {
      const auto [a, b] = f.edges[i];
      const auto [c, d] = f.edges[j];
      const int o1 = orientation(a, b, c), o2 = orientation(a, b, d), o3 = orientation(c, d, a),
                o4 = orientation(c, d, b);
      const bool proper = o1 * o2 < 0 && o3 * o4 < 0;
      const bool overlap =
          o1 == 0 && o2 == 0 &&
          (strictly_inside_segment(a, b, c) || strictly_inside_segment(a, b, d) || strictly_inside_segment(c, d, a) ||
           strictly_inside_segment(c, d, b) || (a == c && b == d) || (a == d && b == c));
      if (proper || overlap) {
        const std::string also =
            f.source.empty() || j >= f.edge_lines.size() ? "" : " (line " + std::to_string(f.edge_lines[j]) + ")";
        throw InputError(where(f.edge_lines, i) + "edge features " + point_text(a) + "-" + point_text(b) + " and " +
                         point_text(c) + "-" + point_text(d) + also +
                         (proper ? " cross between grid points" : " overlap"));
      }
    }
}

FeatureCheck check_tin_features(const Tin& tin, const TinFeatures& f) {
  FeatureCheck check;
  const auto key = [](glm::ivec2 p) { return (std::uint64_t(std::uint32_t(p.x)) << 32) | std::uint32_t(p.y); };
  std::unordered_set<std::uint64_t> used;
  for (const auto& t : tin.triangles)
    for (std::uint32_t v : t) used.insert(key(tin.vertices[v]));
  for (glm::ivec2 p : f.points) {
    if (!used.count(key(p))) {
      ++check.missing_points;
      if (check.first_problem.empty()) check.first_problem = "point feature " + point_text(p) + " is not a TIN vertex";
    }
  }
  for (const auto& [a, b] : f.edges) {
    // The TIN edges on the feature's segment, as parameter intervals, must cover [0, 1].
    std::vector<std::pair<double, double>> pieces;
    const glm::dvec2 da(a), e(b - a);
    const double len2 = glm::dot(e, e);
    const auto param = [&](glm::ivec2 p) { return glm::dot(glm::dvec2(p) - da, e) / len2; };
    for (const auto& t : tin.triangles)
      for (int k = 0; k < 3; ++k) {
        const glm::ivec2 u = tin.vertices[t[std::size_t(k)]], w = tin.vertices[t[std::size_t((k + 1) % 3)]];
        if (cross(a, b, u) != 0 || cross(a, b, w) != 0) continue;
        double s0 = param(u), s1 = param(w);
        if (s0 > s1) std::swap(s0, s1);
        if (s1 <= 0 || s0 >= 1) continue;
        pieces.emplace_back(s0, s1);
      }
    std::sort(pieces.begin(), pieces.end());
    double reach = 0;
    for (const auto& [s0, s1] : pieces) {
      if (s0 > reach + 1e-12) break;
      reach = std::max(reach, s1);
    }
    if (reach < 1 - 1e-12) {
      ++check.broken_edges;
      if (check.first_problem.empty()) {
        check.first_problem = "edge feature " + point_text(a) + "-" + point_text(b) + " is not made of TIN edges";
      }
    }
  }
  return check;
}

}  // namespace pvr
