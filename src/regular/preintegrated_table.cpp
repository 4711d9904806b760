#include "pvr/regular/preintegrated_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pvr/core/optical_model.hpp"

namespace pvr {
namespace {

// Running integrals over the scalar of tau and of colour * tau, sampled finely
// (the transfer function is linear between control points, tau = Omega(O) is not).
class ScalarIntegrals {
 public:
  ScalarIntegrals(const TransferFunction& tf, double lo, double hi) : lo_(lo), h_((hi - lo) / (kSamples - 1)) {
    tau_.resize(kSamples);
    colour_.resize(kSamples);
    for (int i = 0; i < kSamples; ++i) {
      const ColourOpacity co = tf.evaluate(lo + h_ * i);
      tau_[i] = differential_opacity(co.opacity);
      colour_[i] = co.colour;
    }
    depth_.assign(kSamples, 0.0);
    emission_.assign(kSamples, glm::dvec3(0.0));
    for (int i = 1; i < kSamples; ++i) {  // trapezoids
      depth_[i] = depth_[i - 1] + 0.5 * h_ * (tau_[i - 1] + tau_[i]);
      emission_[i] = emission_[i - 1] + 0.5 * h_ * (colour_[i - 1] * tau_[i - 1] + colour_[i] * tau_[i]);
    }
  }

  // Optical depth and emitted colour (per unit opacity) of `length` voxel units
  // over which the scalar runs linearly from a to b.
  void stretch(double a, double b, double length, double& depth, glm::dvec3& colour) const {
    const double tau_a = at(tau_, a);
    if (std::abs(b - a) <= 1e-9 * std::max(1.0, std::abs(a)) + 1e-6 * h_) {
      depth = length * tau_a;
      colour = at(colour_, 0.5 * (a + b));
      return;
    }
    const double dt = at(depth_, b) - at(depth_, a);
    depth = std::max(0.0, length * dt / (b - a));
    const glm::dvec3 de = at(emission_, b) - at(emission_, a);
    colour = std::abs(dt) > 1e-300 ? glm::clamp(de / dt, 0.0, 1.0) : at(colour_, 0.5 * (a + b));
  }

 private:
  static constexpr int kSamples = 8192;
  template <class T>
  T at(const std::vector<T>& v, double s) const {
    const double u = std::clamp((s - lo_) / h_, 0.0, double(kSamples - 1));
    const int i = std::min(int(u), kSamples - 2);
    const double w = u - i;
    return v[i] + (v[i + 1] - v[i]) * w;
  }
  double lo_, h_;
  std::vector<double> tau_, depth_;
  std::vector<glm::dvec3> colour_, emission_;
};

}  // namespace

PreintegratedTable::PreintegratedTable(const TransferFunction& tf, double step, double data_lo, double data_hi) {
  // As TransferTable: a float range, of positive width.
  constexpr double kFloatReach = 0.5 * double(std::numeric_limits<float>::max());
  double lo = std::clamp(tf.min_scalar(), -kFloatReach, kFloatReach);
  double hi = std::clamp(tf.max_scalar(), -kFloatReach, kFloatReach);
  if (!(hi - lo >= 1e-9 * std::max(1.0, std::abs(lo)))) {
    lo -= 0.5;
    hi += 0.5;
  }
  // Extra bins below and above, on the function's lattice, as far as the data reaches.
  const double h = (hi - lo) / (kFunctionBins - 1);
  const auto extra = [&](double reach) {
    return reach > 0.0 ? int(std::min(std::ceil(reach / h), double(kMaxBins))) : 0;
  };
  int below = extra(lo - data_lo), above = extra(data_hi - hi);
  while (kFunctionBins + below + above > kMaxBins) (below > above ? below : above) -= 1;
  bins_ = kFunctionBins + below + above;
  const int kBins = bins_;
  lo -= below * h;
  hi += above * h;
  lo_ = float(lo);
  hi_ = float(hi);
  scale_ = float((kBins - 1) / (hi - lo));
  const ScalarIntegrals integrals(tf, lo, hi);
  // Sub-stretches order emission before the absorption behind it; the depth of
  // each is exact, so a few suffice (the colour's error falls as 1/kSub^2).
  constexpr int kSub = 8;
  entries_.resize(std::size_t(kBins) * kBins);
  depth_.resize(entries_.size());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < kBins; ++i) {
    const double front = lo + (hi - lo) * i / (kBins - 1);
    for (int j = 0; j < kBins; ++j) {
      const double back = lo + (hi - lo) * j / (kBins - 1);
      PremultipliedRgba<double> sum;
      double total_depth = 0;
      for (int m = 0; m < kSub; ++m) {
        double depth;
        glm::dvec3 colour;
        integrals.stretch(front + (back - front) * m / kSub, front + (back - front) * (m + 1) / kSub, step / kSub,
                          depth, colour);
        total_depth += depth;
        const double alpha = -std::expm1(-depth);
        composite_over(sum, PremultipliedRgba<double>{colour.r * alpha, colour.g * alpha, colour.b * alpha, alpha});
      }
      entries_[std::size_t(i) * kBins + std::size_t(j)] = {float(sum.r), float(sum.g), float(sum.b),
                                                           float(std::min(sum.a, 1.0))};
      depth_[std::size_t(i) * kBins + std::size_t(j)] = float(total_depth);
    }
  }
  below_ = entries_.front();
  above_ = entries_.back();
}

PreintegratedTable::Entry PreintegratedTable::inside(float s_front, float s_back, float fraction) const {
  const int kBins = bins_;
  const float u = std::clamp((s_front - lo_) * scale_, 0.0f, float(kBins - 1));
  const float v = std::clamp((s_back - lo_) * scale_, 0.0f, float(kBins - 1));
  const int i = std::min(int(u), kBins - 2), j = std::min(int(v), kBins - 2);
  const float wu = u - float(i), wv = v - float(j);
  const std::size_t at = std::size_t(i) * kBins + std::size_t(j);
  const auto mix = [&](float ea, float eb, float ec, float ed) {
    const float top = ea + (eb - ea) * wv, bottom = ec + (ed - ec) * wv;
    return top + (bottom - top) * wu;
  };
  const Entry &a = entries_[at], &b = entries_[at + 1], &c = entries_[at + kBins], &d = entries_[at + kBins + 1];
  const Entry e{mix(a.r, b.r, c.r, d.r), mix(a.g, b.g, c.g, d.g), mix(a.b, b.b, c.b, d.b),
                mix(a.alpha, b.alpha, c.alpha, d.alpha)};
  if (!(e.alpha > 0.0f)) return {0, 0, 0, 0};
  if (fraction == 1.0f) return e;
  const float depth = mix(depth_[at], depth_[at + 1], depth_[at + kBins], depth_[at + kBins + 1]);
  const float alpha = -std::expm1(-fraction * depth);
  const float ratio = alpha / e.alpha;
  return {e.r * ratio, e.g * ratio, e.b * ratio, alpha};
}

PreintegratedTable::Entry PreintegratedTable::stretch(float s_front, float s_back, float fraction) const {
  // Where the linear scalar crosses lo_ and hi_, as parts of the stretch (0 front, 1 back).
  float cuts[4] = {0.0f, 1.0f, 1.0f, 1.0f};
  int n = 1;
  if (s_back != s_front) {
    for (const float edge : {lo_, hi_}) {
      const float u = (edge - s_front) / (s_back - s_front);
      if (u > 0.0f && u < 1.0f) cuts[n++] = u;
    }
  }
  if (n == 3 && cuts[2] < cuts[1]) std::swap(cuts[1], cuts[2]);
  cuts[n] = 1.0f;
  PremultipliedRgba<float> sum;
  for (int p = 0; p < n; ++p) {
    const float u0 = cuts[p], u1 = cuts[p + 1];
    if (!(u1 > u0)) continue;
    const float a = std::clamp(s_front + (s_back - s_front) * u0, lo_, hi_);
    const float b = std::clamp(s_front + (s_back - s_front) * u1, lo_, hi_);
    const Entry e = inside(a, b, fraction * (u1 - u0));
    composite_over(sum, PremultipliedRgba<float>{e.r, e.g, e.b, e.alpha});
  }
  return {sum.r, sum.g, sum.b, sum.a};
}

}  // namespace pvr
