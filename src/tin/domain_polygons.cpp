#include "domain_polygons.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

#include "pvr/core/error.hpp"

namespace pvr::tin_detail {
namespace {

std::uint64_t key(P p) { return (std::uint64_t(std::uint32_t(p.x)) << 32) | std::uint32_t(p.y); }

struct DirectedEdge {
  P from, to;
  bool shared;  // on a cut: the piece on the other side has it reversed
};

// The boundary of the valid grid triangles, with the domain on the left; on a
// cut column the vertical edges between two valid triangles count for both sides.
std::vector<DirectedEdge> boundary_edges(const HeightField& h, const std::vector<char>& cut) {
  std::vector<DirectedEdge> edges;
  const auto add = [&](bool a, bool b, P pa, P qa, bool shared_if_both) {
    if (a && b) {
      if (shared_if_both) {
        edges.push_back({pa, qa, true});
        edges.push_back({qa, pa, true});
      }
    } else if (a) {
      edges.push_back({pa, qa, false});
    } else if (b) {
      edges.push_back({qa, pa, false});
    }
  };
  for (int y = 0; y < h.height; ++y)
    for (int x = 0; x + 1 < h.width; ++x)  // horizontal: upper(x, y) has (x,y)->(x+1,y)
      add(h.grid_triangle_valid(x, y, true), h.grid_triangle_valid(x, y - 1, false), {x, y}, {x + 1, y}, false);
  for (int y = 0; y + 1 < h.height; ++y)
    for (int x = 0; x < h.width; ++x)  // vertical: upper(x-1, y) has (x,y)->(x,y+1)
      add(h.grid_triangle_valid(x - 1, y, true), h.grid_triangle_valid(x, y, false), {x, y}, {x, y + 1},
          cut[std::size_t(x)] != 0);
  for (int y = 0; y + 1 < h.height; ++y)
    for (int x = 0; x + 1 < h.width; ++x)  // diagonal: lower(x, y) has (x,y)->(x+1,y+1)
      add(h.grid_triangle_valid(x, y, false), h.grid_triangle_valid(x, y, true), {x, y}, {x + 1, y + 1}, false);
  return edges;
}

struct Loop {
  std::vector<P> points;
  std::vector<char> shared;  // of the edge leaving each point
  std::int64_t twice_area = 0;
};

// Loops of boundary edges. Where several loops meet at a vertex (a pinch), each
// keeps to its own wedge: leaving along the first edge clockwise from the way back.
std::vector<Loop> trace_loops(const std::vector<DirectedEdge>& edges, std::unordered_set<std::uint64_t>& pinches) {
  std::unordered_map<std::uint64_t, std::vector<int>> leaving;
  for (int i = 0; i < int(edges.size()); ++i) leaving[key(edges[std::size_t(i)].from)].push_back(i);
  for (const auto& [k, list] : leaving)
    if (list.size() > 1) pinches.insert(k);
  std::vector<char> used(edges.size(), 0);
  std::vector<Loop> loops;
  for (int start = 0; start < int(edges.size()); ++start) {
    if (used[std::size_t(start)]) continue;
    Loop loop;
    int e = start;
    while (true) {
      used[std::size_t(e)] = 1;
      const DirectedEdge& d = edges[std::size_t(e)];
      loop.points.push_back(d.from);
      loop.shared.push_back(d.shared ? 1 : 0);
      const glm::dvec2 back(d.from - d.to);
      int best = -1;
      double best_angle = 10;
      for (int c : leaving[key(d.to)]) {
        if (used[std::size_t(c)] && c != start) continue;
        const glm::dvec2 out(edges[std::size_t(c)].to - edges[std::size_t(c)].from);
        double clockwise = -std::atan2(back.x * out.y - back.y * out.x, glm::dot(back, out));
        if (clockwise <= 1e-12) clockwise += 2 * std::numbers::pi;
        if (clockwise < best_angle) best_angle = clockwise, best = c;
      }
      PVR_CHECK(best >= 0, "greedy-cuts: the domain boundary does not close");
      if (best == start) break;
      e = best;
    }
    for (std::size_t i = 0; i < loop.points.size(); ++i) {
      const P a = loop.points[i], b = loop.points[(i + 1) % loop.points.size()];
      loop.twice_area += std::int64_t(a.x) * b.y - std::int64_t(b.x) * a.y;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

// Does segment a-b cross column c strictly between its ends, and not at a grid point?
bool crosses_column_between_grid_points(P a, P b, int c) {
  if (std::min(a.x, b.x) >= c || std::max(a.x, b.x) <= c) return false;
  return (std::int64_t(c - a.x) * (b.y - a.y)) % (b.x - a.x) != 0;
}

// The 1-D greedy min-link pass over the grid points pts[0..n]: from each kept
// point as far as the segment fits. Keeps both ends.
std::vector<P> simplify_run(const std::vector<P>& pts, const SegmentFits& fits, int sides) {
  std::vector<P> kept{pts.front()};
  std::size_t i = 0;
  const std::size_t n = pts.size() - 1;
  while (i < n) {
    std::size_t j = i + 1;
    while (j + 1 <= n && fits(pts[i], pts[j + 1], sides)) ++j;
    kept.push_back(pts[j]);
    i = j;
  }
  return kept;
}

// The same run gives the same vertices from either side: simplify from the smaller end.
std::vector<P> simplify_canonically(std::vector<P> pts, const SegmentFits& fits, int sides) {
  const bool reversed = key(pts.back()) < key(pts.front());
  if (reversed) {
    std::reverse(pts.begin(), pts.end());
    sides = ((sides & 1) << 1) | ((sides & 2) >> 1);
  }
  std::vector<P> kept = simplify_run(pts, fits, sides);
  if (reversed) std::reverse(kept.begin(), kept.end());
  return kept;
}

std::vector<P> grid_points_of(P a, P b) {
  const int g = std::gcd(std::abs(b.x - a.x), std::abs(b.y - a.y));
  const P step = (b - a) / g;
  std::vector<P> pts;
  for (int s = 0; s <= g; ++s) pts.push_back(a + step * s);
  return pts;
}

}  // namespace

DomainPlan plan_domain(const HeightField& dem, const TinFeatures& features, const SegmentFits& fits) {
  DomainPlan plan;
  std::vector<char> cut(std::size_t(dem.width), 0);
  std::unordered_set<std::uint64_t> pinches;
  std::vector<Loop> loops;
  // Open every hole with a cut column through it, avoiding columns that an edge
  // feature crosses between grid points; repeat while a piece still has a hole.
  for (int round = 0;; ++round) {
    pinches.clear();
    loops = trace_loops(boundary_edges(dem, cut), pinches);
    std::vector<std::pair<int, int>> holes;  // open column ranges (xmin, xmax)
    for (const Loop& l : loops) {
      if (l.twice_area >= 0) continue;
      int x0 = dem.width, x1 = -1;
      for (P p : l.points) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
      holes.emplace_back(x0, x1);
    }
    if (holes.empty()) break;
    PVR_CHECK(round <= dem.width, "greedy-cuts: could not open the NODATA holes");
    std::sort(holes.begin(), holes.end(), [](auto l, auto r) { return l.second < r.second; });
    int last = -1;
    for (const auto& [x0, x1] : holes) {
      if (last > x0 && last < x1) continue;  // already stabbed by the previous choice
      int chosen = -1;
      for (int c = x1 - 1; c > x0 && chosen < 0; --c) {
        if (cut[std::size_t(c)]) continue;
        bool conflict = false;
        for (const auto& [a, b] : features.edges) conflict = conflict || crosses_column_between_grid_points(a, b, c);
        if (!conflict) chosen = c;
      }
      if (chosen < 0) {
        throw InputError(
            dem.description + ": edge features cross every column through the NODATA hole between columns " +
            std::to_string(x0) + " and " + std::to_string(x1) + " between grid points; split them on a column");
      }
      cut[std::size_t(chosen)] = 1;
      plan.cut_columns.push_back(chosen);
      last = chosen;
    }
  }
  std::sort(plan.cut_columns.begin(), plan.cut_columns.end());

  // Edge features: split where they meet a cut or touch another feature's end,
  // then simplify along their own grid points.
  std::vector<P> feature_ends;
  for (const auto& [a, b] : features.edges) feature_ends.insert(feature_ends.end(), {a, b});
  std::unordered_set<std::uint64_t> constraint_keys;
  const auto keep_point = [&](P p) {
    if (constraint_keys.insert(key(p)).second) plan.constraint_points.push_back(p);
  };
  for (P p : features.points) keep_point(p);
  for (const auto& [a, b] : features.edges) {
    const std::vector<P> pts = grid_points_of(a, b);
    std::vector<std::size_t> breaks{0};
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
      const bool on_cut = cut[std::size_t(pts[i].x)] && a.x != b.x;
      const bool touched = std::find(feature_ends.begin(), feature_ends.end(), pts[i]) != feature_ends.end() ||
                           std::find(features.points.begin(), features.points.end(), pts[i]) != features.points.end();
      if (on_cut || touched) breaks.push_back(i);
    }
    breaks.push_back(pts.size() - 1);
    for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
      const std::vector<P> part(pts.begin() + std::ptrdiff_t(breaks[k]),
                                pts.begin() + std::ptrdiff_t(breaks[k + 1]) + 1);
      const std::vector<P> kept = simplify_canonically(part, fits, 3);
      for (std::size_t i = 0; i + 1 < kept.size(); ++i) plan.constraint_edges.emplace_back(kept[i], kept[i + 1]);
      for (P p : kept) keep_point(p);
    }
  }

  // Vertices every piece must keep: turns, changes between cut and boundary,
  // pinches, and constraint points on the boundary.
  std::unordered_set<std::uint64_t> fixed = pinches;
  for (const Loop& l : loops) {
    const std::size_t n = l.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const P in = l.points[i] - l.points[(i + n - 1) % n], out = l.points[(i + 1) % n] - l.points[i];
      if (in != out || l.shared[i] != l.shared[(i + n - 1) % n]) fixed.insert(key(l.points[i]));
    }
  }
  for (P p : plan.constraint_points) fixed.insert(key(p));

  for (const Loop& l : loops) {
    const std::size_t n = l.points.size();
    std::size_t start = n;
    for (std::size_t i = 0; i < n && start == n; ++i)
      if (fixed.count(key(l.points[i]))) start = i;
    PVR_CHECK(start != n, "greedy-cuts: a boundary loop without corners");
    std::vector<P> polygon;
    std::vector<P> run{l.points[start]};
    for (std::size_t s = 1; s <= n; ++s) {
      const P p = l.points[(start + s) % n];
      run.push_back(p);
      if (fixed.count(key(p))) {
        // A run is all cut or all boundary (a change of kind is a fixed vertex); a cut has pieces on both sides.
        const int sides = l.shared[(start + s + n - 1) % n] ? 3 : 1;
        const std::vector<P> kept = simplify_canonically(run, fits, sides);
        polygon.insert(polygon.end(), kept.begin(), kept.end() - 1);
        run.assign(1, p);
      }
    }
    plan.loops.push_back(std::move(polygon));
  }
  return plan;
}

}  // namespace pvr::tin_detail
