#pragma once
// Light along one ray segment inside a tetrahedron, where the scalar varies
// linearly from s_front to s_back over `length` world units (section 2.3's
// emission-absorption model).
//
// The continuous model: between transfer-function control points the colour
// c(s) and the extinction tau(s) vary linearly in s, tau at each control point
// being Omega(O) = ln(1/(1-O)) per unit length (equation 4; the unit length is
// a world distance, --unit-length). Within each piece cut at the control
// points both vary linearly along the ray, and the segment's opacity and
// premultiplied colour have closed forms (erfcx / Dawson, see
// gaussian_integrals.hpp): that is the Exact mode. Midpoint evaluates the
// transfer function once, at the middle scalar; Preintegrated looks the pair
// (s_front, s_back) up in a table integrated exactly for one length and scales
// it to the segment's length. The naive reference caster integrates the same
// model numerically (reference_integral) so the closed forms are checked
// against something independent of them.
#include <algorithm>
#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "pvr/core/optical_model.hpp"
#include "pvr/core/transfer_function.hpp"

namespace pvr {

enum class SegmentIntegration { Exact, Midpoint, Preintegrated };
inline constexpr EnumNames<SegmentIntegration, 3> kSegmentIntegrationNames{
    "integration",
    {{{SegmentIntegration::Exact, "exact"},
      {SegmentIntegration::Midpoint, "midpoint"},
      {SegmentIntegration::Preintegrated, "preintegrated"}}}};

using Rgba = PremultipliedRgba<double>;

// The transfer function as colour and extinction (per world unit) at its control points.
class ExtinctionModel {
 public:
  ExtinctionModel(const TransferFunction& tf, double unit_length);

  struct Point {
    double scalar;
    glm::dvec3 colour;
    double extinction;
  };
  const std::vector<Point>& points() const { return points_; }
  const std::vector<double>& per_scalar() const { return per_scalar_; }  // 1 / each piece's scalar span
  Point at(double scalar) const;  // linear between control points, ends held (inline below)
  double unit_length() const { return unit_length_; }

 private:
  std::vector<Point> points_;
  std::vector<double> per_scalar_;  // 1 / the scalar span from each point to the next: no division a lookup
  double unit_length_;
};

// Exact closed form, split at the control points between s_front and s_back.
Rgba integrate_exact(const ExtinctionModel& model, double s_front, double s_back, double length);
// One evaluation at (s_front + s_back) / 2, the segment taken as homogeneous (inline below).
inline Rgba integrate_midpoint(const ExtinctionModel& model, double s_front, double s_back, double length);
// High-accuracy numerical quadrature of the same model (sub-segments of optical
// depth <= 1/64, 4-point Gauss-Legendre each, composited): the reference.
Rgba reference_integral(const ExtinctionModel& model, double s_front, double s_back, double length);

// Pre-integration (Roettger, Kraus and Ertl 2000): a size x size table over
// (s_front, s_back) in the transfer function's scalar range, integrated exactly
// for `table_length` and stored as colour per unit opacity and optical depth; a
// segment of another length keeps the colour ratio and scales the depth.
class PreintegrationTable {
 public:
  PreintegrationTable(const ExtinctionModel& model, double table_length, int size = 256);
  Rgba lookup(double s_front, double s_back, double length) const;
  std::size_t bytes() const { return table_.size() * sizeof(glm::vec4); }

 private:
  std::vector<glm::vec4> table_;  // rgb / alpha, optical depth
  int size_;
  double lo_, scale_, table_length_;
};

// Several stretches of one ray, integrated together: they are independent
// until composited, so their work need not wait on the compositing chain, and
// the midpoint's runs in AVX2 lanes (stretch_lanes.cpp).
struct StretchBatch {
  static constexpr int kSize = 12;  // a whole number of AVX2 registers
  double s_front[kSize], s_back[kSize], length[kSize];
  int size = 0;
};
struct StretchColours {  // premultiplied, one per stretch of a batch
  double r[StretchBatch::kSize], g[StretchBatch::kSize], b[StretchBatch::kSize], a[StretchBatch::kSize];
};

// The integration a caster uses, chosen once: skips stretches whose scalar
// range the transfer function leaves fully transparent (no work for empty space).
class SegmentIntegrator {
 public:
  // table_length: the pre-integration table's length (a typical stretch).
  SegmentIntegrator(const TransferFunction& tf, double unit_length, SegmentIntegration mode, double table_length);
  Rgba operator()(double s_front, double s_back, double length) const {
    if (!clear_.empty() && is_clear(std::min(s_front, s_back), std::max(s_front, s_back))) return {};
    switch (mode_) {
      case SegmentIntegration::Midpoint: return integrate_midpoint(model_, s_front, s_back, length);
      case SegmentIntegration::Preintegrated: return table_->lookup(s_front, s_back, length);
      default: return integrate_exact(model_, s_front, s_back, length);
    }
  }
  // The same as operator() on each stretch of `batch`, to within rounding.
  void operator()(const StretchBatch& batch, StretchColours& out) const;
  const ExtinctionModel& model() const { return model_; }
  std::size_t bytes() const { return table_ ? table_->bytes() : 0; }

 private:
  void integrate_one_by_one(const StretchBatch& batch, int from, StretchColours& out) const;
  // The pieces between control points for the midpoint's lanes: each piece's
  // first point and the differences to the next. Up to four pieces a lane picks
  // its piece's values by permuting one register; up to kMostPieces by blends.
  static constexpr std::size_t kMostPieces = 15;
  struct PieceTable {
    alignas(32) double scalar[kMostPieces + 1], per_scalar[kMostPieces + 1], r[kMostPieces + 1], g[kMostPieces + 1],
        b[kMostPieces + 1], extinction[kMostPieces + 1], dr[kMostPieces + 1], dg[kMostPieces + 1], db[kMostPieces + 1],
        dextinction[kMostPieces + 1];
    std::size_t pieces = 0;
  };
  std::optional<PieceTable> pieces_;  // none: more pieces, or one point
  bool is_clear(double lo, double hi) const {
    for (const auto& [a, b] : clear_)
      if (a <= lo && hi <= b) return true;
    return false;
  }
  std::vector<std::pair<double, double>> clear_;  // scalar ranges of zero opacity (closed)
  ExtinctionModel model_;
  SegmentIntegration mode_;
  std::shared_ptr<const PreintegrationTable> table_;
};

// Inline, the three a sweep calls once per stretch (its innermost work): out
// of line, their records came back through memory, and the caller's wider
// loads of them could not be forwarded from the callee's stores.
inline ExtinctionModel::Point ExtinctionModel::at(double s) const {
  if (!(s > points_.front().scalar)) return points_.front();  // NaN included
  if (s >= points_.back().scalar) return points_.back();
  const auto hi =
      std::upper_bound(points_.begin(), points_.end(), s, [](double v, const Point& p) { return v < p.scalar; });
  const Point& b = *hi;
  const Point& a = *(hi - 1);
  const double t = (s - a.scalar) * per_scalar_[std::size_t(hi - points_.begin()) - 1];
  return {s, a.colour + (b.colour - a.colour) * t, a.extinction + (b.extinction - a.extinction) * t};
}

inline Rgba integrate_midpoint(const ExtinctionModel& model, double s0, double s1, double length) {
  if (!(length > 0.0)) return {};
  const ExtinctionModel::Point p = model.at(0.5 * (s0 + s1));
  const double alpha = opacity_of_depth(p.extinction * length);
  return {p.colour.r * alpha, p.colour.g * alpha, p.colour.b * alpha, alpha};
}

inline Rgba PreintegrationTable::lookup(double s0, double s1, double length) const {
  if (!(length > 0.0)) return {};
  const auto coordinate = [&](double s, int& i, double& f) {
    const double x = std::clamp((s - lo_) * scale_, 0.0, double(size_ - 1));
    i = std::min(int(x), size_ - 2);
    f = x - i;
  };
  int i, j;
  double fi, fj;
  coordinate(s0, i, fi);
  coordinate(s1, j, fj);
  const auto at = [&](int a, int b) { return glm::dvec4(table_[std::size_t(a) * size_ + b]); };
  const glm::dvec4 v =
      (at(i, j) * (1 - fj) + at(i, j + 1) * fj) * (1 - fi) + (at(i + 1, j) * (1 - fj) + at(i + 1, j + 1) * fj) * fi;
  const double alpha = opacity_of_depth(v.a * (length / table_length_));
  return {v.r * alpha, v.g * alpha, v.b * alpha, alpha};
}

}  // namespace pvr
