#pragma once
// The emission-absorption model of section 2.3 (equations 1-9).
//
// A transfer function gives, per scalar value, a colour c and a *unit opacity*
// O: the opacity of a slab one voxel unit thick. Equation 4 turns it into the
// differential opacity Omega = ln(1/(1-O)). With emission E = c * Omega, a
// segment of length d with constant properties has (equation 7)
//     alpha = 1 - exp(-Omega d),   premultiplied colour = (E/Omega) alpha = c alpha,
// so a thick slab tends to colour c. The Taylor model replaces the exponential
// by its first-order term: alpha = min(1, Omega d).
// Segments are combined front to back with the over operator (equations 8-9)
// on colours premultiplied by opacity.
#include <algorithm>
#include <cmath>

#include "pvr/core/enum_names.hpp"

namespace pvr {

enum class ExponentialModel { Exact, Taylor };
inline constexpr EnumNames<ExponentialModel, 2> kExponentialModelNames{
    "exponential model", {{{ExponentialModel::Exact, "exact"}, {ExponentialModel::Taylor, "taylor"}}}};

// O -> 1 would make Omega infinite; we cap it. A segment of 1/1000 voxel at the
// cap still absorbs all but e^-10 of the light, and no Inf or NaN can arise.
inline constexpr double kMaxDifferentialOpacity = 1.0e4;

// Equation 4: Omega = ln(1/(1-O)), computed with log1p for O near 0.
inline double differential_opacity(double unit_opacity) {
  if (!(unit_opacity > 0.0)) return 0.0;  // also maps NaN to 0
  if (unit_opacity >= 1.0) return kMaxDifferentialOpacity;
  return std::min(kMaxDifferentialOpacity, -std::log1p(-unit_opacity));
}

// 1 - e^-depth, the opacity of an optical depth, to a few ulps and cheaper
// than expm1 (the sweep takes one a stretch): below 1/4, where 1 - exp would
// cancel, its series to depth^12 (the next term is under 1e-16 of the sum);
// above, 1 - exp(-depth), whose rounding is then under 1e-15 of the sum.
inline double opacity_of_depth(double depth) {
  if (!(depth >= 0.25)) {
    if (!(depth > -0.25)) return -std::expm1(-depth);  // negative (no physical depth) or NaN: as before
    // Sum over i of (-1)^i d^(i+1) / (i+1)!, i = 0..11, by Estrin's scheme
    // (a short chain of dependent operations, not Horner's twelve).
    const double d = depth, d2 = d * d, d4 = d2 * d2, d8 = d4 * d4;
    const double p0 = 1 - d * (1.0 / 2), p1 = 1.0 / 6 - d * (1.0 / 24), p2 = 1.0 / 120 - d * (1.0 / 720);
    const double p3 = 1.0 / 5040 - d * (1.0 / 40320), p4 = 1.0 / 362880 - d * (1.0 / 3628800);
    const double p5 = 1.0 / 39916800 - d * (1.0 / 479001600);
    return d * ((p0 + p1 * d2) + (p2 + p3 * d2) * d4 + (p4 + p5 * d2) * d8);
  }
  return 1.0 - std::exp(-depth);
}

// Opacity of a segment of `length` (in voxel units) of differential opacity omega.
template <class Real>
inline Real segment_alpha(Real omega, Real length, ExponentialModel model) {
  const Real x = omega * length;
  if (model == ExponentialModel::Exact) return -std::expm1(-x);
  return std::min(Real(1), x);
}

// Opacity correction for a sample step: alpha' = 1 - (1 - alpha)^(step/unit).
// Same as segment_alpha(differential_opacity(alpha), step, Exact).
inline double corrected_opacity(double unit_opacity, double step) {
  return segment_alpha(differential_opacity(unit_opacity), step, ExponentialModel::Exact);
}

// Premultiplied RGBA: rgb already multiplied by a.
template <class Real>
struct PremultipliedRgba {
  Real r = 0, g = 0, b = 0, a = 0;
};

// front = front over back (equations 8 and 9).
template <class Real>
inline void composite_over(PremultipliedRgba<Real>& front, const PremultipliedRgba<Real>& back) {
  const Real t = Real(1) - front.a;
  front.r += back.r * t;
  front.g += back.g * t;
  front.b += back.b * t;
  front.a += back.a * t;
}

template <class Real>
inline PremultipliedRgba<Real> over(PremultipliedRgba<Real> front, const PremultipliedRgba<Real>& back) {
  composite_over(front, back);
  return front;
}

// Closed forms a ray caster must reproduce for a slab of constant colour c and
// unit opacity O, depth z, sampled in segments of length d (tests use these).
// Exact model, equation 7: I = (E/Omega)(1 - e^{-Omega z}) = c (1 - e^{-Omega z}).
inline double slab_intensity_exact(double colour, double unit_opacity, double depth) {
  return colour * -std::expm1(-differential_opacity(unit_opacity) * depth);
}
// Taylor model: z/d segments each of alpha min(1, Omega d): I = c (1 - (1 - alpha)^(z/d)).
inline double slab_intensity_taylor(double colour, double unit_opacity, double depth, double step) {
  const double alpha = std::min(1.0, differential_opacity(unit_opacity) * step);
  if (alpha >= 1.0) return colour;
  return colour * -std::expm1((depth / step) * std::log1p(-alpha));
}

}  // namespace pvr
