#include "pvr/tin/greedy_cuts.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "pvr/core/error.hpp"

namespace pvr {
namespace {

using P = glm::ivec2;
using Polygon = std::vector<P>;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// Orientation by CGAL's exact predicate: +1 counter-clockwise (left turn), 0, -1.
int orientation(P a, P b, P c) {
  return int(CGAL::orientation(Kernel::Point_2(a.x, a.y), Kernel::Point_2(b.x, b.y), Kernel::Point_2(c.x, c.y)));
}

// The same sign with integers, for the per-grid-point scans (exact too).
std::int64_t cross(P a, P b, P c) {
  return std::int64_t(b.x - a.x) * (c.y - a.y) - std::int64_t(b.y - a.y) * (c.x - a.x);
}

bool in_closed_triangle(P a, P b, P c, P q) {  // (a, b, c) counter-clockwise
  return orientation(a, b, q) >= 0 && orientation(b, c, q) >= 0 && orientation(c, a, q) >= 0;
}

bool on_segment(P a, P b, P q) {
  return orientation(a, b, q) == 0 && std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= q.y && q.y <= std::max(a.y, b.y);
}

// Closed segments share any point.
bool segments_touch(P a, P b, P c, P d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d), o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4 && o1 * o2 <= 0 && o3 * o4 <= 0) return true;
  return on_segment(a, b, c) || on_segment(a, b, d) || on_segment(c, d, a) || on_segment(c, d, b);
}

// Strictly inside a simple polygon (winding number, exact); on the boundary is outside.
bool strictly_inside(const Polygon& poly, P q) {
  int winding = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const P a = poly[i], b = poly[(i + 1) % poly.size()];
    if (on_segment(a, b, q)) return false;
    if (a.y <= q.y) {
      if (b.y > q.y && orientation(a, b, q) > 0) ++winding;
    } else if (b.y <= q.y && orientation(a, b, q) < 0) {
      --winding;
    }
  }
  return winding != 0;
}

std::int64_t twice_area(const Polygon& poly) {
  std::int64_t s = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const P a = poly[i], b = poly[(i + 1) % poly.size()];
    s += std::int64_t(a.x) * b.y - std::int64_t(b.x) * a.y;
  }
  return s;
}

class Simplifier {
 public:
  Simplifier(const HeightField& dem, const GreedyCutsOptions& o, const TriangleSink& emit)
      : h_(dem), eps_(o.epsilon), strong_(o.feasibility == Feasibility::Strong), emit_(emit) {
    double scale = 1;
    for (double v : dem.heights) scale = std::max(scale, std::abs(v));
    tolerance_ = 1e-9 * scale;  // rounding of the plane evaluation, not a relaxation of epsilon
  }

  GreedyCutsStats run() {
    std::vector<Polygon> todo{initial_polygon()};
    while (!todo.empty()) {
      Polygon poly = std::move(todo.back());
      todo.pop_back();
      triangulate(poly, todo);
    }
    return stats_;
  }

 private:
  double z(P p) const { return h_.at(p.x, p.y); }

  // Worst vertical deviation of triangle (a, b, c) from the DEM, stopping early once over epsilon
  // unless `full` is asked for (the fallback wants the true worst).
  double deviation(P a, P b, P c, bool full = false) const {
    const double det = double(cross(a, b, c));
    const double za = z(a), zb = z(b), zc = z(c);
    const double limit = full ? 1e300 : eps_ + tolerance_;
    double worst = 0;
    const int x0 = std::min({a.x, b.x, c.x}), x1 = std::max({a.x, b.x, c.x});
    const int y0 = std::min({a.y, b.y, c.y}), y1 = std::max({a.y, b.y, c.y});
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const P q(x, y);
        const std::int64_t wa = cross(b, c, q), wb = cross(c, a, q), wc = cross(a, b, q);
        if (wa < 0 || wb < 0 || wc < 0) continue;
        const double plane = (double(wa) * za + double(wb) * zb + double(wc) * zc) / det;
        worst = std::max(worst, std::abs(plane - h_.at(x, y)));
        if (worst > limit) return worst;
      }
    }
    if (strong_) {
      const P v[3] = {a, b, c};
      for (int k = 0; k < 3; ++k) {
        worst = std::max(worst, edge_deviation(v[k], v[(k + 1) % 3]));
        if (worst > limit) return worst;
      }
    }
    return worst;
  }

  // The DEM's own surface (squares split by their (x,y)-(x+1,y+1) diagonal) against the
  // segment a-b where it crosses the grid's edges (Figure 25's circles).
  double edge_deviation(P a, P b) const {
    double worst = 0;
    const glm::dvec2 da(a), db(b);
    const double za = z(a), zb = z(b);
    const auto at = [&](double u) {  // u in (0, 1) along a -> b
      const double x = da.x + u * (db.x - da.x), y = da.y + u * (db.y - da.y);
      const int ix = std::min(int(std::floor(x)), h_.width - 2), iy = std::min(int(std::floor(y)), h_.height - 2);
      const double fx = x - ix, fy = y - iy;
      // Linear on the square's triangle holding (fx, fy).
      const double h00 = h_.at(ix, iy), h11 = h_.at(ix + 1, iy + 1);
      const double surface = fx >= fy ? h00 + fx * (h_.at(ix + 1, iy) - h00) + fy * (h11 - h_.at(ix + 1, iy))
                                      : h00 + fy * (h_.at(ix, iy + 1) - h00) + fx * (h11 - h_.at(ix, iy + 1));
      worst = std::max(worst, std::abs(za + u * (zb - za) - surface));
    };
    for (int i = std::min(a.x, b.x) + 1; i < std::max(a.x, b.x); ++i) at((i - da.x) / (db.x - da.x));
    for (int j = std::min(a.y, b.y) + 1; j < std::max(a.y, b.y); ++j) at((j - da.y) / (db.y - da.y));
    const int ka = a.x - a.y, kb = b.x - b.y;
    for (int d = std::min(ka, kb) + 1; d < std::max(ka, kb); ++d) at(double(d - ka) / double(kb - ka));
    return worst;
  }

  bool feasible(P a, P b, P c) const { return deviation(a, b, c) <= eps_ + tolerance_; }

  void output(P a, P b, P c) {
    emit_(a, b, c);
    ++stats_.triangles;
  }

  // 1-D greedy min-link along one side: from each kept point, go as far as the
  // segment stays within epsilon of every sample it passes.
  void simplify_side(P from, P to, Polygon& out) const {
    const P step = glm::sign(to - from);
    const int n = std::max(std::abs(to.x - from.x), std::abs(to.y - from.y));
    int i = 0;
    out.push_back(from);
    while (i < n) {
      int j = i + 1;
      while (j + 1 <= n) {
        const int k = j + 1;
        bool ok = true;
        const double zi = z(from + step * i), zk = z(from + step * k);
        for (int m = i + 1; m < k && ok; ++m) {
          const double line = zi + (zk - zi) * double(m - i) / double(k - i);
          ok = std::abs(line - z(from + step * m)) <= eps_ + tolerance_;
        }
        if (!ok) break;
        j = k;
      }
      if (j < n) out.push_back(from + step * j);
      i = j;
    }
  }

  Polygon initial_polygon() const {
    const int w = h_.width - 1, hh = h_.height - 1;
    Polygon poly;
    simplify_side({0, 0}, {w, 0}, poly);
    simplify_side({w, 0}, {w, hh}, poly);
    simplify_side({w, hh}, {0, hh}, poly);
    simplify_side({0, hh}, {0, 0}, poly);
    return poly;
  }

  // Triangle (a = poly[ia], b = poly[ia+1], p) lies inside the polygon: p inside
  // (or the vertex poly[ip]), no other vertex in the closed triangle, and no
  // edge touching a new edge (b-p, p-a) away from their shared corners. An edge
  // at a can still leave a through the triangle and cross b-p; one at b, p-a.
  // (One at p would have to cross the polygon edge a-b.)
  bool valid_bite(const Polygon& poly, std::size_t ia, P p, long ip) const {
    const std::size_t n = poly.size(), ib = (ia + 1) % n;
    const P a = poly[ia], b = poly[ib];
    if (orientation(a, b, p) <= 0) return false;
    if (ip < 0 && !strictly_inside(poly, p)) return false;
    for (std::size_t k = 0; k < n; ++k) {
      if (k == ia || k == ib || long(k) == ip) continue;
      if (in_closed_triangle(a, b, p, poly[k])) return false;
    }
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t l = (k + 1) % n;
      if (k == ia && l == ib) continue;  // the edge a-b itself
      const bool at_a = k == ia || l == ia, at_b = k == ib || l == ib, at_p = long(k) == ip || long(l) == ip;
      if (at_p) continue;
      if (!at_b && segments_touch(b, p, poly[k], poly[l])) return false;
      if (!at_a && segments_touch(p, a, poly[k], poly[l])) return false;
    }
    return true;
  }

  long vertex_index(const Polygon& poly, P p) const {
    for (std::size_t k = 0; k < poly.size(); ++k)
      if (poly[k] == p) return long(k);
    return -1;
  }

  // Removes triangle (poly[j], poly[j+1], poly[k]) from poly, leaving the two
  // polygons on either side of the apex k (either may be empty).
  static void split_at(const Polygon& poly, std::size_t j, std::size_t k, std::vector<Polygon>& todo) {
    const std::size_t n = poly.size();
    Polygon first, second;
    for (std::size_t i = (j + 1) % n;; i = (i + 1) % n) {  // j+1 .. k
      first.push_back(poly[i]);
      if (i == k) break;
    }
    for (std::size_t i = k;; i = (i + 1) % n) {  // k .. j
      second.push_back(poly[i]);
      if (i == j) break;
    }
    if (first.size() >= 3) todo.push_back(std::move(first));
    if (second.size() >= 3) todo.push_back(std::move(second));
  }

  bool cut_ears(Polygon& poly) {
    bool any = false;
    for (std::size_t i = 0; poly.size() > 3 && i < poly.size();) {
      const std::size_t n = poly.size();
      const P a = poly[(i + n - 1) % n], tip = poly[i], b = poly[(i + 1) % n];
      bool ear = orientation(a, tip, b) > 0;
      for (std::size_t k = 0; ear && k < n; ++k) {
        if (k == i || k == (i + n - 1) % n || k == (i + 1) % n) continue;
        if (in_closed_triangle(a, tip, b, poly[k])) ear = false;
      }
      if (ear && feasible(a, tip, b)) {
        output(a, tip, b);
        ++stats_.ears;
        poly.erase(poly.begin() + std::ptrdiff_t(i));
        any = true;
        if (i > 0) --i;  // the neighbours may have become ears
        continue;
      }
      ++i;
    }
    return any;
  }

  // Takes triangle (poly[i], poly[i+1], p); returns true when poly was split
  // (its pieces are on `todo`), false when p was inserted into poly.
  bool bite(Polygon& poly, std::size_t i, P p, long ip, std::vector<Polygon>& todo) {
    const std::size_t n = poly.size();
    output(poly[i], poly[(i + 1) % n], p);
    if (ip >= 0) {  // the apex is a vertex: the polygon falls in two
      split_at(poly, i, std::size_t(ip), todo);
      ++stats_.splits;
      return true;
    }
    poly.insert(poly.begin() + std::ptrdiff_t(i + 1), p);
    // Split: the edge nearest the new vertex may close a second triangle on it.
    const std::size_t k = i + 1, m = poly.size();
    double best = 1e300;
    long best_edge = -1;
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t l = (j + 1) % m;
      if (j == k || l == k || j == (k + m - 1) % m || l == (k + 1) % m) continue;  // edges at p or its neighbours
      const glm::dvec2 u(poly[j]), v(poly[l]), q(p);
      const double t = std::clamp(glm::dot(q - u, v - u) / glm::dot(v - u, v - u), 0.0, 1.0);
      const double d = glm::length(u + (v - u) * t - q);
      if (d < best) {
        best = d;
        best_edge = long(j);
      }
    }
    if (best_edge >= 0) {
      const std::size_t j = std::size_t(best_edge);
      if (valid_bite(poly, j, p, long(k)) && feasible(poly[j], poly[(j + 1) % m], p)) {
        output(poly[j], poly[(j + 1) % m], p);
        split_at(poly, j, k, todo);
        ++stats_.splits;
        return true;
      }
    }
    return false;
  }

  // Greedy biting: along each edge's inward perpendicular through its midpoint,
  // from distance |e| halving. 0: nothing, 1: bitten, 2: split.
  int greedy_bite(Polygon& poly, std::vector<Polygon>& todo) {
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const P a = poly[i], b = poly[(i + 1) % poly.size()];
      const glm::dvec2 e(b - a), mid = (glm::dvec2(a) + glm::dvec2(b)) * 0.5;
      const double len = glm::length(e);
      const glm::dvec2 normal(-e.y / len, e.x / len);  // towards the interior (left of a -> b)
      for (double d = len; d >= 0.5; d *= 0.5) {
        const glm::dvec2 c = mid + normal * d;
        const P p(int(std::lround(c.x)), int(std::lround(c.y)));
        if (p.x < 0 || p.y < 0 || p.x >= h_.width || p.y >= h_.height) continue;
        const long ip = vertex_index(poly, p);
        if (!valid_bite(poly, i, p, ip) || !feasible(a, b, p)) continue;
        ++stats_.bites;
        return bite(poly, i, p, ip, todo) ? 2 : 1;
      }
    }
    return 0;
  }

  // Edge splitting: the longest edges first, a grid point just inside near their
  // middle (or a third, a quarter of the way), making a thin feasible triangle.
  bool split_edge(Polygon& poly, std::vector<Polygon>& todo, int& result) {
    std::vector<std::size_t> order(poly.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    const auto length2 = [&](std::size_t i) {
      const P e = poly[(i + 1) % poly.size()] - poly[i];
      return std::int64_t(e.x) * e.x + std::int64_t(e.y) * e.y;
    };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return length2(x) > length2(y); });
    for (std::size_t i : order) {
      const P a = poly[i], b = poly[(i + 1) % poly.size()];
      const glm::dvec2 e(b - a);
      const double len = glm::length(e);
      const glm::dvec2 normal(-e.y / len, e.x / len);
      for (double f : {0.5, 1.0 / 3, 2.0 / 3, 0.25, 0.75}) {
        for (double t : {0.5, 1.0, 1.5, 2.0, 3.0}) {
          const glm::dvec2 c = glm::dvec2(a) + e * f + normal * t;
          const P p(int(std::lround(c.x)), int(std::lround(c.y)));
          if (p.x < 0 || p.y < 0 || p.x >= h_.width || p.y >= h_.height) continue;
          const long ip = vertex_index(poly, p);
          if (!valid_bite(poly, i, p, ip) || !feasible(a, b, p)) continue;
          ++stats_.edge_splits;
          result = bite(poly, i, p, ip, todo) ? 2 : 1;
          return true;
        }
      }
    }
    return false;
  }

  // Calls visit(edge, p, vertex index of p or -1) for every valid bite of the
  // polygon: every grid point of its bounding box against every edge, until
  // visit returns true.
  template <class Visit>
  void for_each_valid_bite(const Polygon& poly, Visit&& visit) const {
    int x0 = h_.width, x1 = 0, y0 = h_.height, y1 = 0;
    for (const P& v : poly) {
      x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
    }
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const P a = poly[i], b = poly[(i + 1) % poly.size()];
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const P p(x, y);
          if (cross(a, b, p) <= 0) continue;
          const long ip = vertex_index(poly, p);
          if (valid_bite(poly, i, p, ip) && visit(i, p, ip)) return;
        }
    }
  }

  // The exhaustive search that guarantees termination for weak feasibility
  // (section 6.3.3): the first feasible bite anywhere.
  bool full_search(Polygon& poly, std::vector<Polygon>& todo, int& result) {
    bool found = false;
    std::size_t edge = 0;
    P apex{};
    long apex_index = -1;
    for_each_valid_bite(poly, [&](std::size_t i, P p, long ip) {
      if (!feasible(poly[i], poly[(i + 1) % poly.size()], p)) return false;
      found = true, edge = i, apex = p, apex_index = ip;
      return true;
    });
    if (!found) return false;
    ++stats_.full_searches;
    result = bite(poly, edge, apex, apex_index, todo) ? 2 : 1;
    return true;
  }

  // Nothing feasible at all (possible with strong feasibility): the ear that
  // deviates least, so the algorithm always ends; where collinear vertices
  // leave no clean ear, the least-deviating bite.
  void least_deviation_ear(Polygon& poly, std::vector<Polygon>& todo) {
    const std::size_t n = poly.size();
    double best = 1e300;
    long best_i = -1;
    for (std::size_t i = 0; i < n; ++i) {
      const P a = poly[(i + n - 1) % n], tip = poly[i], b = poly[(i + 1) % n];
      if (orientation(a, tip, b) <= 0) continue;
      bool ear = true;
      for (std::size_t k = 0; ear && k < n; ++k) {
        if (k == i || k == (i + n - 1) % n || k == (i + 1) % n) continue;
        if (in_closed_triangle(a, tip, b, poly[k])) ear = false;
      }
      if (!ear) continue;
      const double d = deviation(a, tip, b, true);
      if (d < best) {
        best = d;
        best_i = long(i);
      }
    }
    if (best_i < 0) {
      least_deviation_bite(poly, todo);
      return;
    }
    const std::size_t i = std::size_t(best_i);
    output(poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
    ++stats_.fallbacks;
    poly.erase(poly.begin() + std::ptrdiff_t(i));
  }

  void least_deviation_bite(Polygon& poly, std::vector<Polygon>& todo) {
    double best = 1e300;
    std::size_t best_i = 0;
    P best_p{};
    long best_ip = -1;
    for_each_valid_bite(poly, [&](std::size_t i, P p, long ip) {
      const double d = deviation(poly[i], poly[(i + 1) % poly.size()], p, true);
      if (d < best) best = d, best_i = i, best_p = p, best_ip = ip;
      return false;
    });
    if (best == 1e300) throw Error("greedy-cuts: no triangle fits inside a polygon (it is not simple)");
    ++stats_.fallbacks;
    if (bite(poly, best_i, best_p, best_ip, todo)) poly.clear();  // split: the pieces are queued
  }

  void triangulate(Polygon poly, std::vector<Polygon>& todo) {
    while (poly.size() >= 3) {
      stats_.peak_polygon_vertices = std::max(stats_.peak_polygon_vertices, poly.size() + pending_vertices(todo));
      if (twice_area(poly) == 0) return;  // collinear remains: no area left
      if (poly.size() == 3 && feasible(poly[0], poly[1], poly[2])) {
        output(poly[0], poly[1], poly[2]);
        return;
      }
      if (cut_ears(poly)) continue;
      const int b = greedy_bite(poly, todo);
      if (b == 2) return;
      if (b == 1) continue;
      int result = 0;
      if (split_edge(poly, todo, result) || full_search(poly, todo, result)) {
        if (result == 2) return;
        continue;
      }
      least_deviation_ear(poly, todo);
    }
  }

  static std::size_t pending_vertices(const std::vector<Polygon>& todo) {
    std::size_t n = 0;
    for (const auto& p : todo) n += p.size();
    return n;
  }

  const HeightField& h_;
  double eps_;
  bool strong_;
  double tolerance_ = 0;
  const TriangleSink& emit_;
  GreedyCutsStats stats_;
};

}  // namespace

GreedyCutsStats greedy_cuts(const HeightField& dem, const GreedyCutsOptions& options, const TriangleSink& emit) {
  if (!(options.epsilon >= 0) || !std::isfinite(options.epsilon)) {
    throw InputError("epsilon must be a non-negative number, found " + std::to_string(options.epsilon));
  }
  if (dem.width < 2 || dem.height < 2) {
    throw InputError(dem.description + ": Greedy-Cuts needs at least 2x2 samples, found " + std::to_string(dem.width) +
                     "x" + std::to_string(dem.height));
  }
  if (dem.valid_count() != dem.heights.size()) {
    throw InputError(dem.description + ": " + std::to_string(dem.heights.size() - dem.valid_count()) +
                     " NODATA samples; holes in the TIN are not supported yet");
  }
  return Simplifier(dem, options, emit).run();
}

Tin greedy_cuts_tin(const HeightField& dem, const GreedyCutsOptions& options, GreedyCutsStats* stats) {
  Tin tin;
  std::unordered_map<std::uint64_t, std::uint32_t> ids;
  const auto id = [&](glm::ivec2 p) {
    const std::uint64_t key = (std::uint64_t(std::uint32_t(p.x)) << 32) | std::uint32_t(p.y);
    auto [it, inserted] = ids.emplace(key, std::uint32_t(tin.vertices.size()));
    if (inserted) tin.vertices.push_back(p);
    return it->second;
  };
  const GreedyCutsStats s = greedy_cuts(dem, options, [&](glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) {
    tin.triangles.push_back({id(a), id(b), id(c)});
  });
  if (stats) *stats = s;
  return tin;
}

}  // namespace pvr
