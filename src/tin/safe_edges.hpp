#pragma once
// Greedy-Cuts' look-ahead under strong feasibility (internal to tin/). Strong
// feasibility can paint itself into a corner (section 6.3.3): a new polygon edge
// that no strongly feasible triangle on its inner side fits. So every new edge
// must be safe: closable by thin triangles down to the grid. The middle thin
// apex q must give edges that fit along themselves (for a triangle with no grid
// point inside, that is strong feasibility) and are safe in turn; a unit edge of
// the grid is safe (the grid triangle beside it has no error). Memoised; an edge
// found too deep is unsafe. Measured: 20-50x fewer least-deviation ears than a
// one-step look-ahead. Near an earlier pass's dead ends a new edge must also be
// primitive (hold no grid point inside): such points could never become vertices,
// and that is how the dead ends arose.
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "grid_predicates.hpp"
#include "pvr/io/height_field.hpp"
#include "vertical_error.hpp"

namespace pvr::tin_detail {

// The grid points on the first lattice line parallel to u -> w, on its left,
// nearest the edge's middle first, while f returns false (at most `limit`).
// A triangle (u, w, q) with such a q holds no grid point but its edge's own.
template <class F>
bool for_each_thin_apex(const HeightField& h, P u, P w, int limit, F&& f) {
  const int g = std::gcd(std::abs(w.x - u.x), std::abs(w.y - u.y));
  const P step = (w - u) / g;
  std::int64_t s, t;
  extended_gcd(step.x, step.y, s, t);  // s*step.x + t*step.y = 1: (-t, s) lies on the line
  const glm::dvec2 off(double(-t), double(s)), dir(step);
  const std::int64_t centre = std::llround(g * 0.5 - glm::dot(off, dir) / glm::dot(dir, dir));
  const auto inside = [&](P q) { return q.x >= 0 && q.y >= 0 && q.x < h.width && q.y < h.height; };
  bool left_open = true, right_open = true;
  for (int i = 0; i < limit && (left_open || right_open); ++i) {
    const std::int64_t k = centre + ((i % 2) ? -(i + 1) / 2 : i / 2);
    const P q = u + P(int(-t + k * step.x), int(s + k * step.y));
    if (!inside(q)) {
      ((i % 2) ? left_open : right_open) = false;
      continue;
    }
    if (f(q)) return true;
  }
  return false;
}

class SafeEdges {
 public:
  // primitive_boxes: boxes (x0, y0, x1, y1) around an earlier pass's dead ends.
  SafeEdges(const HeightField& dem, const VerticalError& error, const std::vector<std::array<int, 4>>& primitive_boxes);

  bool safe(P u, P w, int depth = 0) const;
  // An edge near a dead end that holds grid points inside.
  bool must_be_primitive(P u, P w) const;
  bool any_primitive() const { return any_primitive_; }

 private:
  void mark_primitive_cells(const std::vector<std::array<int, 4>>& boxes);
  const HeightField& h_;
  const VerticalError& error_;
  bool any_primitive_;
  std::vector<std::uint8_t> primitive_cells_;
  int primitive_cells_x_ = 0;
  mutable std::unordered_map<std::uint64_t, std::pair<P, std::pair<P, bool>>> memo_;
};

}  // namespace pvr::tin_detail
