#include "polygon_triangulation.hpp"

#include <algorithm>

#include "grid_predicates.hpp"

namespace pvr::tin_detail {
namespace {

// O'Rourke's in-cone test: does the diagonal from corner i towards b leave i
// into the polygon's interior (between its edges to prev and next)?
bool in_cone(P prev, P at, P next, P b) {
  if (orientation(prev, at, next) >= 0) return orientation(at, b, prev) > 0 && orientation(b, at, next) > 0;
  return !(orientation(at, b, next) >= 0 && orientation(b, at, prev) >= 0);
}

}  // namespace

PolygonTriangulation triangulate_min_max(const std::vector<P>& polygon, const TriangleCost& cost, double limit) {
  constexpr double kUnfilled = std::numeric_limits<double>::infinity();
  PolygonTriangulation result;
  const int n = int(polygon.size());
  if (n < 3 || n > kMaxTriangulatedPolygon) return result;
  const auto at = [&](int i) { return polygon[(i % n + n) % n]; };
  // inside[i][j]: i-j may be an edge of the triangulation (a side, or an inner diagonal).
  std::array<char, kMaxTriangulatedPolygon * kMaxTriangulatedPolygon> inside{};
  for (int i = 0; i < n; ++i) {
    inside[i * n + (i + 1) % n] = inside[((i + 1) % n) * n + i] = 1;
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      const P a = polygon[i], b = polygon[j];
      bool ok = in_cone(at(i - 1), a, at(i + 1), b) && in_cone(at(j - 1), b, at(j + 1), a);
      for (int m = 0; m < n && ok; ++m) {
        if (m != i && m != j && on_segment(a, b, polygon[m])) ok = false;
        const int m1 = (m + 1) % n;
        if (m == i || m == j || m1 == i || m1 == j) continue;
        if (segments_touch(a, b, polygon[m], polygon[m1])) ok = false;
      }
      inside[i * n + j] = inside[j * n + i] = ok;
    }
  }
  // best[i][j]: the sub-polygon i, i+1, ..., j closed by i-j; split[i][j]: its apex.
  std::array<double, kMaxTriangulatedPolygon * kMaxTriangulatedPolygon> best;
  std::array<int, kMaxTriangulatedPolygon * kMaxTriangulatedPolygon> split;
  std::fill_n(best.begin(), n * n, kUnfilled);
  for (int i = 0; i + 1 < n; ++i) best[i * n + i + 1] = 0;
  for (int gap = 2; gap < n; ++gap)
    for (int i = 0; i + gap < n; ++i) {
      const int j = i + gap;
      if (!inside[i * n + j]) continue;
      double& here = best[i * n + j];
      for (int k = i + 1; k < j; ++k) {
        const double sides = std::max(best[i * n + k], best[k * n + j]);
        if (sides >= here || sides > limit) continue;
        if (cross(polygon[i], polygon[k], polygon[j]) <= 0) continue;
        const double c = cost(i, k, j);
        if (c > limit) continue;
        const double worst = std::max(sides, c);
        if (worst < here) here = worst, split[i * n + j] = k;
      }
    }
  if (best[n - 1] == kUnfilled) return result;
  result.worst = best[n - 1];
  std::array<std::array<int, 2>, 2 * kMaxTriangulatedPolygon> todo;  // a depth-first stack: at most n - 1 deep
  int pending = 0;
  todo[pending++] = {0, n - 1};
  while (pending > 0) {
    const auto [i, j] = todo[--pending];
    if (j - i < 2) continue;
    const int k = split[i * n + j];
    result.triangles.push_back({i, k, j});
    todo[pending++] = {i, k};
    todo[pending++] = {k, j};
  }
  return result;
}

}  // namespace pvr::tin_detail
