#pragma once
// A transfer function sampled into a table for the fast render path, for one
// sample step and exponential model. Each entry holds the colour and the
// opacity of one step-long segment at evenly spaced scalars, alpha =
// 1 - exp(-Omega step) (or its Taylor form), so the opacity correction
// alpha' = 1 - (1 - O)^step costs nothing per sample. Lookups interpolate
// linearly between entries.
// The table is itself a piecewise-linear function, and opacity_nonzero_in()
// answers for that function, so presence acceleration classifies with exactly
// the opacities the renderer will use.
#include <vector>

#include "pvr/core/optical_model.hpp"
#include "pvr/core/transfer_function.hpp"

namespace pvr {

class TransferTable {
 public:
  static constexpr int kEntries = 1024;  // 16 KiB: stays in L1 beside the volume's cache lines
  struct Entry {
    float r, g, b, alpha;
  };

  TransferTable(const TransferFunction& tf, double step, ExponentialModel model);

  Entry lookup(float scalar) const {
    float u = (scalar - origin_) * scale_;
    u = u < 0.0f ? 0.0f : (u > float(kEntries - 1) ? float(kEntries - 1) : u);
    int i = int(u);
    if (i > kEntries - 2) i = kEntries - 2;
    const float w = u - float(i);
    const Entry& a = entries_[i];
    const Entry& b = entries_[i + 1];
    return {a.r + (b.r - a.r) * w, a.g + (b.g - a.g) * w, a.b + (b.b - a.b) * w, a.alpha + (b.alpha - a.alpha) * w};
  }

  bool opacity_nonzero_in(float lo, float hi) const;

  std::size_t bytes() const { return entries_.size() * sizeof(Entry) + nonzero_prefix_.size() * sizeof(int); }

 private:
  float origin_ = 0, scale_ = 0;
  std::vector<Entry> entries_;
  std::vector<int> nonzero_prefix_;  // running count of entries with nonzero opacity
};

}  // namespace pvr
