#include "vertical_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "grid_predicates.hpp"

namespace pvr::tin_detail {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Triangles whose box holds more grid points than this get a sparse first pass.
constexpr std::int64_t kSparseScanArea = 256;
constexpr int kSparseScanStride = 4;

}  // namespace

VerticalError::VerticalError(const HeightField& dem, double epsilon, bool strong)
    : h_(dem), eps_(epsilon), strong_(strong), has_nodata_(dem.valid_count() != dem.heights.size()) {
  double scale = 1;
  for (std::size_t i = 0; i < dem.heights.size(); ++i)
    if (dem.valid[i]) scale = std::max(scale, std::abs(dem.heights[i]));
  tolerance_ = kRoundingTolerance * scale;
}

double VerticalError::triangle(P a, P b, P c, bool full, bool at_grid_points_only) const {
  return triangle_up_to(a, b, c, full ? kInfinity : eps_ + tolerance_, at_grid_points_only);
}

namespace {

// The closed triangle's grid points on row y: columns lo..hi (exact integer spans).
inline void row_span(const P v[3], int y, std::int64_t& lo, std::int64_t& hi) {
  for (int k = 0; k < 3 && lo <= hi; ++k) {
    const P p = v[k], q = v[(k + 1) % 3];
    const std::int64_t dy = q.y - p.y, k_ = std::int64_t(q.x - p.x) * (y - p.y) + dy * p.x;
    if (dy > 0) hi = std::min(hi, floor_div(k_, dy));
    else if (dy < 0) lo = std::max(lo, ceil_div(k_, dy));
    else if (std::int64_t(q.x - p.x) * (y - p.y) < 0) hi = lo - 1;
  }
}

// The plane through the triangle's corners: z = za + gx (x - a.x) + gy (y - a.y).
struct Plane {
  double za, gx, gy;
};

inline Plane plane_of(P a, P b, P c, double za, double zb, double zc) {
  const double det = double(cross(a, b, c)), dzb = zb - za, dzc = zc - za;
  return {za, (dzb * (c.y - a.y) - dzc * (b.y - a.y)) / det, (dzc * (b.x - a.x) - dzb * (c.x - a.x)) / det};
}

}  // namespace

double VerticalError::worst_point(P a, P b, P c, P& where) const {
  const auto [za, gx, gy] = plane_of(a, b, c, z(a), z(b), z(c));
  const Box box = box_of(a, b, c);
  const P v[3] = {a, b, c};
  double worst = 0;
  for (int y = box.lo.y; y <= box.hi.y; ++y) {
    std::int64_t lo = box.lo.x, hi = box.hi.x;
    row_span(v, y, lo, hi);
    const double row = za + gy * (y - a.y) - gx * a.x;
    const double* heights = &h_.heights[h_.index(0, y)];
    for (std::int64_t x = lo; x <= hi; ++x) {
      const double e = std::abs(row + gx * double(x) - heights[x]);
      if (e > worst && !(P(int(x), y) == a || P(int(x), y) == b || P(int(x), y) == c)) worst = e, where = P(int(x), y);
    }
  }
  return worst;
}

double VerticalError::triangle_up_to(P a, P b, P c, double limit, bool at_grid_points_only) const {
  const bool full = limit == kInfinity;
  const auto [za, gx, gy] = plane_of(a, b, c, z(a), z(b), z(c));
  const Box box = box_of(a, b, c);
  const P v[3] = {a, b, c};
  double worst = 0;
  const auto scan = [&](int stride) {
    for (int y = box.lo.y; y <= box.hi.y; y += stride) {
      std::int64_t lo = box.lo.x, hi = box.hi.x;
      row_span(v, y, lo, hi);
      if (stride > 1) lo += (stride - (lo - box.lo.x) % stride) % stride;
      const double row = za + gy * (y - a.y) - gx * a.x;
      const double* heights = &h_.heights[h_.index(0, y)];
      const std::uint8_t* valid = &h_.valid[h_.index(0, y)];
      for (std::int64_t x = lo; x <= hi; x += stride) {
        if (has_nodata_ && !valid[x]) return kInfinity;
        worst = std::max(worst, std::abs(row + gx * double(x) - heights[x]));
        if (worst > limit) return worst;
      }
    }
    return worst;
  };
  const bool big = std::int64_t(box.hi.x - box.lo.x) * (box.hi.y - box.lo.y) > kSparseScanArea;
  if (!full && big && scan(kSparseScanStride) > limit) return worst;
  if (scan(1) > limit) return worst;
  if (strong_ && !at_grid_points_only) {
    for (int k = 0; k < 3 && worst <= limit; ++k) worst = std::max(worst, edge(v[k], v[(k + 1) % 3]));
  }
  return worst;
}

double VerticalError::edge(P a, P b) const {
  double worst = 0;
  const glm::dvec2 da(a), db(b);
  const double za = z(a), zb = z(b);
  const auto at = [&](double u) {  // u in (0, 1) along a -> b
    const double x = da.x + u * (db.x - da.x), y = da.y + u * (db.y - da.y);
    const int ix = std::clamp(int(std::floor(x)), 0, h_.width - 2),
              iy = std::clamp(int(std::floor(y)), 0, h_.height - 2);
    const double fx = x - ix, fy = y - iy;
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

double VerticalError::segment(P a, P b) const {
  if (strong_) return edge(a, b);
  const int g = std::gcd(std::abs(b.x - a.x), std::abs(b.y - a.y));
  const P step = (b - a) / std::max(g, 1);
  double worst = 0;
  for (int s = 1; s < g; ++s) {
    const P q = a + step * s;
    worst = std::max(worst, std::abs(z(a) + (z(b) - z(a)) * double(s) / g - z(q)));
  }
  return worst;
}

}  // namespace pvr::tin_detail
