#include "pvr/tin/tin_checker.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

namespace pvr {
namespace {

using I64 = std::int64_t;

// Twice the signed area of (a, b, c): exact for grid coordinates.
I64 orient(glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) {
  return I64(b.x - a.x) * I64(c.y - a.y) - I64(b.y - a.y) * I64(c.x - a.x);
}

// Top-left rule for a counter-clockwise triangle (in x right, y down grid
// coordinates the "counter-clockwise" sense is orient > 0): a point on an edge
// belongs to the triangle when the edge is a top edge (horizontal, interior
// below) or a left edge.
bool owns_edge_point(glm::ivec2 a, glm::ivec2 b) {
  const glm::ivec2 e = b - a;
  return (e.y == 0 && e.x < 0) || e.y > 0;
}

bool valid_grid_triangle(const HeightField& h, int x, int y, bool upper) {
  if (x < 0 || y < 0 || x >= h.width - 1 || y >= h.height - 1) return false;
  if (!h.is_valid(x, y) || !h.is_valid(x + 1, y + 1)) return false;
  return upper ? h.is_valid(x + 1, y) : h.is_valid(x, y + 1);
}

// A valid sample is in the domain when one of the six grid triangles around it is valid.
bool in_domain(const HeightField& h, int x, int y) {
  return valid_grid_triangle(h, x, y, true) || valid_grid_triangle(h, x, y, false) ||
         valid_grid_triangle(h, x - 1, y, true) || valid_grid_triangle(h, x, y - 1, false) ||
         valid_grid_triangle(h, x - 1, y - 1, true) || valid_grid_triangle(h, x - 1, y - 1, false);
}

std::uint64_t point_key(glm::ivec2 p) { return (std::uint64_t(std::uint32_t(p.x)) << 32) | std::uint32_t(p.y); }

struct Triangle {
  glm::ivec2 p[3];
  double z[3];
};

double height_on_plane(const Triangle& t, double x, double y) {
  const double det = double(orient(t.p[0], t.p[1], t.p[2]));
  const auto w = [&](int i) {  // barycentric weight of vertex i
    const glm::ivec2 a = t.p[(i + 1) % 3], b = t.p[(i + 2) % 3];
    return (double(b.x - a.x) * (y - a.y) - double(b.y - a.y) * (x - a.x)) / det;
  };
  return w(0) * t.z[0] + w(1) * t.z[1] + w(2) * t.z[2];
}

// The DEM's polyhedral surface at a point on a grid edge (horizontal, vertical
// or the square's (x, y)-(x+1, y+1) diagonal): linear between the edge's ends.
std::optional<double> dem_on_grid_edge(const HeightField& dem, double x, double y) {
  const double fx = std::floor(x), fy = std::floor(y);
  const double u = x - fx, v = y - fy;
  const int ix = int(fx), iy = int(fy);
  const auto h = [&](int c, int r) -> std::optional<double> {
    if (c < 0 || r < 0 || c >= dem.width || r >= dem.height || !dem.is_valid(c, r)) return std::nullopt;
    return dem.at(c, r);
  };
  constexpr double kTol = 1e-12;
  std::optional<double> a, b;
  double w;
  if (u < kTol && v < kTol) return h(ix, iy);
  if (v < kTol) {  // on y = iy
    a = h(ix, iy), b = h(ix + 1, iy), w = u;
  } else if (u < kTol) {  // on x = ix
    a = h(ix, iy), b = h(ix, iy + 1), w = v;
  } else {  // on the diagonal
    a = h(ix, iy), b = h(ix + 1, iy + 1), w = u;
  }
  if (!a || !b) return std::nullopt;
  return *a + (*b - *a) * w;
}

// Net directed edge counts (key: ordered pair of points, value: +1 per edge
// from the smaller point, -1 per edge towards it).
using EdgeBalance = std::unordered_map<std::uint64_t, std::unordered_map<std::uint64_t, int>>;

void add_edge(EdgeBalance& balance, glm::ivec2 a, glm::ivec2 b, int count) {
  const std::uint64_t ka = point_key(a), kb = point_key(b);
  if (ka < kb) balance[ka][kb] += count;
  else balance[kb][ka] -= count;
}

template <class Problem>
void check_edge_balance(const HeightField& dem, const std::vector<Triangle>& triangles, TinCheck& check,
                        Problem& problem) {
  // The TIN's unmatched edges, cut into unit steps of the grid.
  EdgeBalance tin_edges;
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) add_edge(tin_edges, t.p[k], t.p[(k + 1) % 3], 1);
  EdgeBalance open;
  for (const auto& [ka, row] : tin_edges)
    for (const auto& [kb, net] : row) {
      if (net == 0) continue;
      const glm::ivec2 a(int(std::uint32_t(ka >> 32)), int(std::uint32_t(ka))),
          b(int(std::uint32_t(kb >> 32)), int(std::uint32_t(kb)));
      const int g = std::gcd(std::abs(b.x - a.x), std::abs(b.y - a.y));
      const glm::ivec2 step = (b - a) / g;
      const bool grid_step = (step == glm::ivec2(1, 0) || step == glm::ivec2(-1, 0) || step == glm::ivec2(0, 1) ||
                              step == glm::ivec2(0, -1) || step == glm::ivec2(1, 1) || step == glm::ivec2(-1, -1));
      if (!grid_step) {
        check.unmatched_edges += std::size_t(std::abs(net));
        problem("edge (" + std::to_string(a.x) + ", " + std::to_string(a.y) + ")-(" + std::to_string(b.x) + ", " +
                std::to_string(b.y) + ") has no neighbour and is not on the domain's boundary");
        continue;
      }
      for (int s = 0; s < g; ++s) add_edge(open, a + step * s, a + step * (s + 1), net);
    }
  // Minus the domain's boundary, from the valid grid triangles' edges.
  const auto boundary = [&](bool first, bool second, glm::ivec2 from, glm::ivec2 to) {
    if (first && !second) add_edge(open, from, to, -1);
    if (second && !first) add_edge(open, to, from, -1);
  };
  for (int y = 0; y < dem.height; ++y)
    for (int x = 0; x + 1 < dem.width; ++x)
      boundary(valid_grid_triangle(dem, x, y, true), valid_grid_triangle(dem, x, y - 1, false), {x, y}, {x + 1, y});
  for (int y = 0; y + 1 < dem.height; ++y)
    for (int x = 0; x < dem.width; ++x)
      boundary(valid_grid_triangle(dem, x - 1, y, true), valid_grid_triangle(dem, x, y, false), {x, y}, {x, y + 1});
  for (int y = 0; y + 1 < dem.height; ++y)
    for (int x = 0; x + 1 < dem.width; ++x)
      boundary(valid_grid_triangle(dem, x, y, false), valid_grid_triangle(dem, x, y, true), {x, y}, {x + 1, y + 1});
  for (const auto& [ka, row] : open)
    for (const auto& [kb, net] : row) {
      if (net == 0) continue;
      check.unmatched_edges += std::size_t(std::abs(net));
      problem("the TIN's edges and the domain's boundary disagree at (" + std::to_string(std::uint32_t(ka >> 32)) +
              ", " + std::to_string(std::uint32_t(ka)) + ")-(" + std::to_string(std::uint32_t(kb >> 32)) + ", " +
              std::to_string(std::uint32_t(kb)) + ")");
    }
}

}  // namespace

TinCheck check_tin(const HeightField& dem, const Tin& tin, double sliver_degrees) {
  TinCheck check;
  check.min_angle_histogram.assign(18, 0);
  const auto problem = [&](const std::string& what) {
    if (check.first_problem.empty()) check.first_problem = what;
  };
  std::vector<Triangle> triangles;
  for (std::size_t i = 0; i < tin.triangles.size(); ++i) {
    Triangle t{};
    bool ok = true;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = tin.triangles[i][std::size_t(k)];
      if (v >= tin.vertices.size()) {
        ok = false;
        break;
      }
      t.p[k] = tin.vertices[v];
      if (t.p[k].x < 0 || t.p[k].y < 0 || t.p[k].x >= dem.width || t.p[k].y >= dem.height ||
          !dem.is_valid(t.p[k].x, t.p[k].y)) {
        ok = false;
        break;
      }
      t.z[k] = dem.at(t.p[k].x, t.p[k].y);
    }
    if (!ok || orient(t.p[0], t.p[1], t.p[2]) <= 0) {
      ++check.degenerate;
      problem("triangle " + std::to_string(i) + " is degenerate, clockwise, or uses an invalid vertex");
      continue;
    }
    triangles.push_back(t);
    // Smallest angle.
    double smallest = 180;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec2 a(t.p[k]), b(t.p[(k + 1) % 3]), c(t.p[(k + 2) % 3]);
      const glm::dvec2 u = b - a, v = c - a;
      smallest =
          std::min(smallest, std::acos(std::clamp(glm::dot(u, v) / (glm::length(u) * glm::length(v)), -1.0, 1.0)) *
                                 180.0 / std::numbers::pi);
    }
    check.min_angle_degrees = std::min(check.min_angle_degrees, smallest);
    check.min_angle_histogram[std::min<std::size_t>(17, std::size_t(smallest / 5.0))]++;
    if (smallest < sliver_degrees) ++check.slivers;
  }
  if (triangles.empty()) check.min_angle_degrees = 0;

  // Coverage and vertical error at every grid point.
  const std::size_t n = std::size_t(dem.width) * dem.height;
  std::vector<std::uint16_t> owned(n, 0), touched(n, 0);
  std::vector<double> tin_height(n, 0.0);
  for (const Triangle& t : triangles) {
    const int x0 = std::min({t.p[0].x, t.p[1].x, t.p[2].x}), x1 = std::max({t.p[0].x, t.p[1].x, t.p[2].x});
    const int y0 = std::min({t.p[0].y, t.p[1].y, t.p[2].y}), y1 = std::max({t.p[0].y, t.p[1].y, t.p[2].y});
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const glm::ivec2 q(x, y);
        bool inside = true, owns = true;
        for (int k = 0; k < 3 && inside; ++k) {
          const I64 o = orient(t.p[k], t.p[(k + 1) % 3], q);
          if (o < 0) inside = false;
          else if (o == 0 && !owns_edge_point(t.p[k], t.p[(k + 1) % 3])) owns = false;
        }
        if (!inside) continue;
        const std::size_t i = dem.index(x, y);
        if (touched[i] < 65535) ++touched[i];
        if (owns && owned[i] < 65535) ++owned[i];
        tin_height[i] = height_on_plane(t, x, y);
      }
    }
  }
  double sum_sq = 0;
  for (int y = 0; y < dem.height; ++y) {
    for (int x = 0; x < dem.width; ++x) {
      const std::size_t i = dem.index(x, y);
      if (!dem.is_valid(x, y)) {
        // Triangles join valid points only, so even an edge through a NODATA
        // point crosses the hole.
        if (touched[i] > 0) {
          ++check.covered_nodata;
          problem("NODATA point (" + std::to_string(x) + ", " + std::to_string(y) + ") is covered by a triangle");
        }
        continue;
      }
      if (!in_domain(dem, x, y)) {
        ++check.isolated;
        if (touched[i] > 0) {
          ++check.degenerate;
          problem("isolated sample (" + std::to_string(x) + ", " + std::to_string(y) + ") is in a triangle");
        }
        continue;
      }
      ++check.points;
      if (touched[i] == 0) {
        ++check.uncovered;
        problem("grid point (" + std::to_string(x) + ", " + std::to_string(y) + ") is in no triangle");
        continue;
      }
      if (owned[i] > 1) {
        ++check.overlapped;
        problem("grid point (" + std::to_string(x) + ", " + std::to_string(y) + ") is in " + std::to_string(owned[i]) +
                " triangles");
      }
      const double e = std::abs(tin_height[i] - dem.at(x, y));
      check.max_error = std::max(check.max_error, e);
      sum_sq += e * e;
    }
  }
  const std::size_t covered = check.points - check.uncovered;
  check.rms_error = covered ? std::sqrt(sum_sq / double(covered)) : 0.0;
  check.max_error_continuous = check.max_error;

  // T-junctions: a TIN vertex strictly inside some triangle's edge. Vertices are
  // grid points, so walk each edge's grid points.
  std::unordered_set<std::uint64_t> vertex_set;
  const auto key = [](glm::ivec2 p) { return (std::uint64_t(std::uint32_t(p.x)) << 32) | std::uint32_t(p.y); };
  for (const Triangle& t : triangles)
    for (const auto& p : t.p) vertex_set.insert(key(p));
  for (const Triangle& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const glm::ivec2 a = t.p[k], b = t.p[(k + 1) % 3];
      const int g = std::gcd(std::abs(b.x - a.x), std::abs(b.y - a.y));
      const glm::ivec2 step = (b - a) / std::max(g, 1);
      for (int s = 1; s < g; ++s) {
        const glm::ivec2 q = a + step * s;
        if (vertex_set.count(key(q))) {
          ++check.t_junctions;
          problem("vertex (" + std::to_string(q.x) + ", " + std::to_string(q.y) + ") lies inside an edge");
        }
      }
      // Strong feasibility: crossings of this edge with grid edges x = i, y = j
      // and x - y = k (the diagonals), where both surfaces are linear in between.
      const Triangle& tri = t;
      const auto check_at = [&](double x, double y) {
        const auto h = dem_on_grid_edge(dem, x, y);
        if (!h) return;
        const double w = glm::length(glm::dvec2(x, y) - glm::dvec2(a)) / glm::length(glm::dvec2(b - a));
        const double z = tri.z[k] + (tri.z[(k + 1) % 3] - tri.z[k]) * w;
        check.max_error_continuous = std::max(check.max_error_continuous, std::abs(z - *h));
      };
      const glm::dvec2 da(a), db(b);
      for (int i = std::min(a.x, b.x) + 1; i < std::max(a.x, b.x); ++i) {  // x = i
        const double u = (i - da.x) / (db.x - da.x);
        check_at(i, da.y + u * (db.y - da.y));
      }
      for (int j = std::min(a.y, b.y) + 1; j < std::max(a.y, b.y); ++j) {  // y = j
        const double u = (j - da.y) / (db.y - da.y);
        check_at(da.x + u * (db.x - da.x), j);
      }
      const int ka = a.x - a.y, kb = b.x - b.y;  // x - y = d
      for (int d = std::min(ka, kb) + 1; d < std::max(ka, kb); ++d) {
        const double u = (d - ka) / double(kb - ka);
        check_at(da.x + u * (db.x - da.x), da.y + u * (db.y - da.y));
      }
    }
  }
  check_edge_balance(dem, triangles, check, problem);
  return check;
}

}  // namespace pvr
