#include "pvr/core/gaussian_integrals.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace pvr {

double erfcx(double y) {
  if (y < 25.0) {
    // exp(y^2) with y^2 split exactly (fma): rounding y^2 first would cost
    // y^2 * 1e-16 of relative accuracy (6e-14 near 25).
    const double y2 = y * y, low = std::fma(y, y, -y2);
    return std::exp(y2) * std::erfc(y) * (1.0 + low);
  }
  // Asymptotic series sum (-1)^n (2n-1)!! / (2y^2)^n; the first omitted term is
  // below 1e-16 of the sum at y = 25.
  const double r = 1.0 / (y * y);
  return (1.0 - r * (0.5 - r * (0.75 - r * (1.875 - r * (6.5625 - r * (29.53125 - r * 162.421875)))))) /
         (y * std::sqrt(std::numbers::pi));
}

double dawson(double x) {
  const double ax = std::abs(x);
  double value;
  if (ax < 0.2) {
    // D(x) = sum (-1)^n 2^n x^(2n+1) / (2n+1)!!, to n = 8 (the next term is
    // below 1e-19 of the sum at 0.2); Rybicki's sum below would cancel.
    const double x2 = x * x;
    double sum = 256.0 / 34459425.0;
    for (const double c :
         {128.0 / 2027025.0, 64.0 / 135135.0, 32.0 / 10395.0, 16.0 / 945.0, 8.0 / 105.0, 4.0 / 15.0, 2.0 / 3.0, 1.0})
      sum = c - x2 * sum;
    return x * sum;
  }
  if (!(ax <= 50.0)) {  // NaN too: it goes through as NaN, not into the grid's integer index
    // D(x) ~ 1/(2x) sum (2n-1)!! / (2x^2)^n; the first omitted term is below 1e-18 at 50.
    const double r = 1.0 / (x * x);
    return (1.0 + r * (0.5 + r * (0.75 + r * (1.875 + r * (6.5625 + r * 29.53125))))) / (2.0 * x);
  }
  // Rybicki: D(x) = lim 1/sqrt(pi) sum over odd n of exp(-(x'-nh)^2)/n, with the
  // grid centred on the nearest even multiple of h; h = 0.2 makes the error ~e^-61.
  constexpr double h = 0.2;
  constexpr int kTerms = 18;
  static const std::array<double, kTerms + 1> c = [] {
    std::array<double, kTerms + 1> out{};
    for (int i = 1; i <= kTerms; ++i) out[std::size_t(i)] = std::exp(-std::pow((2.0 * i - 1.0) * h, 2));
    return out;
  }();
  const int n0 = 2 * int(0.5 * ax / h + 0.5);
  const double xp = ax - n0 * h;
  double e1 = std::exp(2.0 * xp * h);
  const double e2 = e1 * e1;
  double d1 = n0 + 1, d2 = d1 - 2.0, sum = 0.0;
  for (int i = 1; i <= kTerms; ++i, d1 += 2.0, d2 -= 2.0, e1 *= e2)
    sum += c[std::size_t(i)] * (e1 / d1 + 1.0 / (d2 * e1));
  value = std::exp(-xp * xp) * sum / std::sqrt(std::numbers::pi);
  return x < 0 ? -value : value;
}

namespace {

// Six-point Gauss-Legendre nodes and weights on [0, 1].
constexpr std::array<double, 6> kNodes = {0.033765242898423975, 0.16939530676686776, 0.38069040695840156,
                                          0.61930959304159844,  0.83060469323313224, 0.96623475710157603};
constexpr std::array<double, 6> kWeights = {0.085662246189585178, 0.18038078652406930, 0.23395696728634552,
                                            0.23395696728634552,  0.18038078652406930, 0.085662246189585178};

}  // namespace

double transmittance_integral(double a, double b, double length, double* one_minus) {
  if (!(length > 0.0)) {
    if (one_minus) *one_minus = 0.0;
    return 0.0;
  }
  const double depth = a * length + b * length * length;  // optical depth of the segment
  double j;
  if (depth <= 0.02) {
    // Thin: 1 - e^-phi = phi - phi^2/2 + phi^3/6 - phi^4/24 (+ at most depth^5/120),
    // each power of phi = A x + B x^2 integrated exactly over x in [0, 1].
    const double A = a * length, B = b * length * length;
    const double m1 = A / 2 + B / 3;
    const double m2 = A * A / 3 + A * B / 2 + B * B / 5;
    const double m3 = A * A * A / 4 + 3 * A * A * B / 5 + A * B * B / 2 + B * B * B / 7;
    const double m4 =
        A * A * A * A / 5 + 2 * A * A * A * B / 3 + 6 * A * A * B * B / 7 + A * B * B * B / 2 + B * B * B * B / 9;
    const double k = length * (m1 - m2 / 2 + m3 / 6 - m4 / 24);
    if (one_minus) *one_minus = k;
    return length - k;
  }
  if (depth <= 1.0) {
    // Smooth and gentle: Gauss-Legendre on 1 - T (no cancellation), then T.
    double k = 0.0;
    for (std::size_t i = 0; i < kNodes.size(); ++i) {
      const double u = kNodes[i] * length;
      k += kWeights[i] * -std::expm1(-(a * u + b * u * u));
    }
    k *= length;
    if (one_minus) *one_minus = k;
    return length - k;
  }
  const double curvature = std::abs(b) * length * length;
  if (curvature <= 1e-12 * depth) {
    j = -std::expm1(-a * length) / a;  // constant extinction
  } else if (b > 0.0) {
    const double rb = std::sqrt(b), y0 = a / (2.0 * rb), y1 = y0 + rb * length;
    j = std::sqrt(std::numbers::pi) / (2.0 * rb) * (erfcx(y0) - std::exp(-depth) * erfcx(y1));
  } else {
    const double rb = std::sqrt(-b), z1 = a / (2.0 * rb), z0 = std::max(0.0, z1 - rb * length);
    j = (dawson(z1) - std::exp(-depth) * dawson(z0)) / rb;
  }
  j = std::min(std::max(j, 0.0), length);
  if (one_minus) *one_minus = length - j;
  return j;
}

}  // namespace pvr
