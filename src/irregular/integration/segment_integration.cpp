#include "pvr/irregular/integration/segment_integration.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "pvr/core/error.hpp"
#include "pvr/core/gaussian_integrals.hpp"

namespace pvr {

ExtinctionModel::ExtinctionModel(const TransferFunction& tf, double unit_length) : unit_length_(unit_length) {
  if (!(unit_length > 0.0) || !std::isfinite(unit_length)) throw InputError("--unit-length must be a positive number");
  for (const ControlPoint& p : tf.points())
    points_.push_back({p.scalar, p.colour, differential_opacity(p.opacity) / unit_length});
  for (std::size_t i = 0; i + 1 < points_.size(); ++i)
    per_scalar_.push_back(1.0 / (points_[i + 1].scalar - points_[i].scalar));
}

namespace {

// Calls piece(front, back, length) for each stretch between control points,
// front to back.
template <class Piece>
void for_each_piece(const ExtinctionModel& model, double s0, double s1, double length, Piece&& piece) {
  ExtinctionModel::Point previous = model.at(s0);
  double u_previous = 0.0;
  const auto& points = model.points();
  const auto cut = [&](const ExtinctionModel::Point& p) {
    const double u = length * (p.scalar - s0) / (s1 - s0);
    if (u > u_previous) piece(previous, p, u - u_previous);
    previous = p;
    u_previous = std::max(u_previous, u);
  };
  if (s0 < s1) {
    for (const auto& p : points)
      if (p.scalar > s0 && p.scalar < s1) cut(p);
  } else if (s1 < s0) {
    for (auto it = points.rbegin(); it != points.rend(); ++it)
      if (it->scalar < s0 && it->scalar > s1) cut(*it);
  }
  if (length > u_previous) piece(previous, model.at(s1), length - u_previous);
}

Rgba rgba(const glm::dvec3& c, double a) { return {c.r, c.g, c.b, a}; }

}  // namespace

Rgba integrate_exact(const ExtinctionModel& model, double s0, double s1, double length) {
  Rgba out;
  if (!(length > 0.0)) return out;
  for_each_piece(model, s0, s1, length,
                 [&](const ExtinctionModel::Point& a, const ExtinctionModel::Point& b, double l) {
                   // Transmittance T(u) = exp(-(ta u + (tb - ta) u^2 / (2l))). Integrating
                   // c tau T by parts: colour = c_a (1 - J/l) + c_b (J/l - T(l)), J = int T.
                   const double depth = 0.5 * (a.extinction + b.extinction) * l;
                   if (!(depth > 0.0)) return;
                   double one_minus = 0;
                   transmittance_integral(a.extinction, (b.extinction - a.extinction) / (2.0 * l), l, &one_minus);
                   const double alpha = opacity_of_depth(depth);
                   const double wa = std::clamp(one_minus / l, 0.0, alpha), wb = alpha - wa;
                   composite_over(out, rgba(a.colour * wa + b.colour * wb, alpha));
                 });
  return out;
}

Rgba reference_integral(const ExtinctionModel& model, double s0, double s1, double length) {
  static constexpr std::array<double, 4> kNodes = {0.069431844202973712, 0.33000947820757187, 0.66999052179242813,
                                                   0.93056815579702629};
  static constexpr std::array<double, 4> kWeights = {0.17392742256872693, 0.32607257743127307, 0.32607257743127307,
                                                     0.17392742256872693};
  Rgba out;
  if (!(length > 0.0)) return out;
  for_each_piece(
      model, s0, s1, length, [&](const ExtinctionModel::Point& a, const ExtinctionModel::Point& b, double l) {
        const double depth = 0.5 * (a.extinction + b.extinction) * l;
        const int steps = int(std::clamp(std::ceil(depth * 64.0), 4.0, 65536.0));
        const double h = l / steps;
        for (int i = 0; i < steps; ++i) {
          const double f0 = double(i) / steps, f1 = double(i + 1) / steps;
          const double t0 = a.extinction + (b.extinction - a.extinction) * f0;
          const double t1 = a.extinction + (b.extinction - a.extinction) * f1;
          const glm::dvec3 c0 = a.colour + (b.colour - a.colour) * f0, c1 = a.colour + (b.colour - a.colour) * f1;
          glm::dvec3 colour{0};
          for (std::size_t k = 0; k < kNodes.size(); ++k) {
            const double u = kNodes[k] * h;
            const double tau = t0 + (t1 - t0) * kNodes[k];
            const double optical = t0 * u + (t1 - t0) * u * u / (2.0 * h);
            colour += (c0 + (c1 - c0) * kNodes[k]) * (tau * std::exp(-optical) * kWeights[k] * h);
          }
          composite_over(out, rgba(colour, -std::expm1(-0.5 * (t0 + t1) * h)));
        }
      });
  return out;
}

PreintegrationTable::PreintegrationTable(const ExtinctionModel& model, double table_length, int size)
    : size_(size), table_length_(table_length) {
  if (size < 2) throw InputError("pre-integration table needs at least 2 entries a side");
  if (!(table_length > 0.0)) throw InputError("pre-integration table length must be positive");
  lo_ = model.points().front().scalar;
  double hi = model.points().back().scalar;
  if (!(hi > lo_)) lo_ -= 0.5, hi += 0.5;
  scale_ = (size - 1) / (hi - lo_);
  table_.resize(std::size_t(size) * size);
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j) {
      const Rgba v = integrate_exact(model, lo_ + i / scale_, lo_ + j / scale_, table_length);
      // Colour per unit opacity and optical depth: one exponential per lookup.
      const double a = std::min(v.a, 1.0 - 1e-16);
      const double k = a > 1e-300 ? 1.0 / a : 0.0;
      const double depth = -std::log1p(-a);
      // Vanishing opacity: the colour's limit is the emission ratio c, kept from the integral.
      table_[std::size_t(i) * size + j] =
          a > 1e-300 ? glm::vec4(v.r * k, v.g * k, v.b * k, depth) : glm::vec4(model.at(lo_ + i / scale_).colour, 0.0f);
    }
}

SegmentIntegrator::SegmentIntegrator(const TransferFunction& tf, double unit_length, SegmentIntegration mode,
                                     double table_length)
    : model_(tf, unit_length), mode_(mode) {
  // Maximal runs of control points of zero opacity; the ends are held beyond the first and last.
  const auto& p = model_.points();
  for (std::size_t i = 0; i < p.size();) {
    if (p[i].extinction > 0.0) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < p.size() && p[j + 1].extinction == 0.0) ++j;
    clear_.push_back({i == 0 ? -INFINITY : p[i].scalar, j + 1 == p.size() ? INFINITY : p[j].scalar});
    i = j + 1;
  }
  if (mode == SegmentIntegration::Preintegrated) table_ = std::make_shared<PreintegrationTable>(model_, table_length);
  if (p.size() >= 2 && p.size() - 1 <= kMostPieces) {
    PieceTable t{};
    t.pieces = p.size() - 1;
    for (std::size_t i = 0; i <= kMostPieces; ++i) {
      const std::size_t k = std::min(i, t.pieces - 1);  // unused entries repeat the last piece
      const auto& a = p[k];
      const auto& b = p[k + 1];
      t.scalar[i] = a.scalar, t.per_scalar[i] = model_.per_scalar()[k];
      t.r[i] = a.colour.r, t.g[i] = a.colour.g, t.b[i] = a.colour.b, t.extinction[i] = a.extinction;
      t.dr[i] = b.colour.r - a.colour.r, t.dg[i] = b.colour.g - a.colour.g, t.db[i] = b.colour.b - a.colour.b;
      t.dextinction[i] = b.extinction - a.extinction;
    }
    pieces_ = t;
  }
}

}  // namespace pvr
