#pragma once
// Exact geometry on grid points (internal to tin/): Greedy-Cuts, greedy
// insertion and the feature checks decide with these, and only these. Grid
// coordinates stay below 2^31 and a grid holds at most 2e9 samples, so every
// cross product here is exact in 64-bit integers: no floating-point predicate
// is needed. (The TIN checker keeps its own, on purpose: it is the independent twin.)
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <tuple>
#include <utility>

#include "polygon_set.hpp"

namespace pvr::tin_detail {

// Twice the signed area of (a, b, c): > 0 counter-clockwise (a left turn).
inline std::int64_t cross(P a, P b, P c) {
  return std::int64_t(b.x - a.x) * (c.y - a.y) - std::int64_t(b.y - a.y) * (c.x - a.x);
}

// +1 counter-clockwise, 0 collinear, -1 clockwise.
inline int orientation(P a, P b, P c) {
  const std::int64_t v = cross(a, b, c);
  return (v > 0) - (v < 0);
}

inline bool in_closed_triangle(P a, P b, P c, P q) {  // (a, b, c) counter-clockwise
  return orientation(a, b, q) >= 0 && orientation(b, c, q) >= 0 && orientation(c, a, q) >= 0;
}

inline bool on_segment(P a, P b, P q) {
  return orientation(a, b, q) == 0 && std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= q.y && q.y <= std::max(a.y, b.y);
}

// Closed segments share any point.
inline bool segments_touch(P a, P b, P c, P d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d), o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_segment(a, b, c) || on_segment(a, b, d) || on_segment(c, d, a) || on_segment(c, d, b);
}

inline bool segments_cross_properly(P a, P b, P c, P d) {
  return orientation(a, b, c) * orientation(a, b, d) < 0 && orientation(c, d, a) * orientation(c, d, b) < 0;
}

inline std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

inline std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return -floor_div(-a, b); }

inline Box box_of(P a, P b, P c) {
  return {{std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y})},
          {std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y})}};
}

// s, t with s*x + t*y = gcd(x, y) (> 0).
inline void extended_gcd(std::int64_t x, std::int64_t y, std::int64_t& s, std::int64_t& t) {
  std::int64_t r0 = std::abs(x), r1 = std::abs(y), s0 = 1, s1 = 0, t0 = 0, t1 = 1;
  while (r1 != 0) {
    const std::int64_t q = r0 / r1;
    std::tie(r0, r1) = std::make_pair(r1, r0 - q * r1);
    std::tie(s0, s1) = std::make_pair(s1, s0 - q * s1);
    std::tie(t0, t1) = std::make_pair(t1, t0 - q * t1);
  }
  s = x < 0 ? -s0 : s0;
  t = y < 0 ? -t0 : t0;
}

}  // namespace pvr::tin_detail
