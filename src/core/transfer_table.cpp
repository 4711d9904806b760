#include "pvr/core/transfer_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pvr/core/optical_model.hpp"

namespace pvr {

TransferTable::TransferTable(const TransferFunction& tf, double step, ExponentialModel model) {
  // Samples are floats: a range beyond float's would make the float origin and
  // scale infinite or zero. Half the float range a side keeps hi - lo finite too.
  constexpr double kFloatReach = 0.5 * double(std::numeric_limits<float>::max());
  double lo = std::clamp(tf.min_scalar(), -kFloatReach, kFloatReach);
  double hi = std::clamp(tf.max_scalar(), -kFloatReach, kFloatReach);
  // A table needs a range of positive width; a single control point (or a step
  // at one scalar) gets a unit-wide range around it.
  if (hi - lo < 1e-9 * std::max(1.0, std::abs(lo))) {
    lo -= 0.5;
    hi += 0.5;
  }
  origin_ = float(lo);
  scale_ = float((kEntries - 1) / (hi - lo));
  entries_.resize(kEntries);
  for (int i = 0; i < kEntries; ++i) {
    const double s = lo + (hi - lo) * i / (kEntries - 1);
    const ColourOpacity co = tf.evaluate(s);
    entries_[i] = {float(co.colour.r), float(co.colour.g), float(co.colour.b),
                   float(segment_alpha(differential_opacity(co.opacity), step, model))};
  }
  // nonzero_prefix_[i] = number of entries before i with nonzero opacity.
  nonzero_prefix_.assign(kEntries + 1, 0);
  for (int i = 0; i < kEntries; ++i) nonzero_prefix_[i + 1] = nonzero_prefix_[i] + (entries_[i].alpha > 0.0f ? 1 : 0);
}

bool TransferTable::opacity_nonzero_in(float lo, float hi) const {
  if (hi < lo) std::swap(lo, hi);
  // The table is linear between entries, so opacity is zero on [lo, hi] exactly
  // when it is zero at both ends and at every entry strictly between them. The
  // ends are evaluated with lookup() itself, so rounding matches the renderer.
  if (lookup(lo).alpha > 0.0f || lookup(hi).alpha > 0.0f) return true;
  const float u_lo = std::clamp((lo - origin_) * scale_, 0.0f, float(kEntries - 1));
  const float u_hi = std::clamp((hi - origin_) * scale_, 0.0f, float(kEntries - 1));
  const int first = int(std::floor(u_lo)) + 1, last = int(std::ceil(u_hi)) - 1;
  if (first > last) return false;
  return nonzero_prefix_[last + 1] - nonzero_prefix_[first] > 0;
}

}  // namespace pvr
