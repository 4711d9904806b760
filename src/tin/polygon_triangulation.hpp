#pragma once
// The triangulation of a small simple polygon that keeps its worst triangle
// best (internal to tin/): decimation fills the hole a removed vertex leaves
// with it. Dynamic programming over the polygon's sub-chains (O(n^3) triangles
// for n corners), using only diagonals that lie inside the polygon, decided by
// exact integer predicates; the triangle cost is the caller's (the vertical
// error), asked lazily and only where it could still improve the answer.
#include <array>
#include <limits>
#include <vector>

#include "polygon_set.hpp"

namespace pvr::tin_detail {

// Polygons with more corners than this are not triangulated (their vertex stays).
inline constexpr int kMaxTriangulatedPolygon = 24;

struct PolygonTriangulation {
  double worst = std::numeric_limits<double>::infinity();  // the largest triangle cost; infinite: none within the limit
  std::vector<std::array<int, 3>> triangles;               // indices into the polygon, counter-clockwise
  bool found() const { return worst != std::numeric_limits<double>::infinity(); }
};

// `polygon` is simple and counter-clockwise (consecutive collinear corners are
// allowed: no triangle is made flat). cost(i, j, k) is asked only for
// counter-clockwise triangles with inside diagonals; a cost over `limit`
// rules the triangle out.
// A reference to the caller's cost (no copy, no allocation: it is asked in
// the innermost loop); it must outlive the call it is passed to.
class TriangleCost {
 public:
  template <class F>
  TriangleCost(const F& f)  // NOLINT: implicit, as std::function's
      : object_(&f), call_([](const void* o, int i, int j, int k) { return (*static_cast<const F*>(o))(i, j, k); }) {}
  double operator()(int i, int j, int k) const { return call_(object_, i, j, k); }

 private:
  const void* object_;
  double (*call_)(const void*, int, int, int);
};
PolygonTriangulation triangulate_min_max(const std::vector<P>& polygon, const TriangleCost& cost, double limit);

}  // namespace pvr::tin_detail
