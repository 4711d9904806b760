#pragma once
// Pre-integrated classification for the regular caster (Engel, Kraus and Ertl
// 2001): the colour and opacity of a whole step-long stretch of ray whose
// scalar runs linearly from s_front to s_back, looked up by the pair. A sharp
// transfer function (an opacity step at one scalar) is then integrated
// wherever the scalar crosses it, not only where a sample happens to land, so
// it needs no fine step.
//
// The model is the post-classified one the reference converges to: extinction
// tau(s) = Omega(O(s)) per voxel unit (equation 4) with the transfer function's
// O and colour linear between control points. Each entry is integrated from
// prefix integrals of tau and colour * tau over the scalar, exact in the
// optical depth, in sub-stretches for the order of emission and absorption.
#include <vector>

#include "pvr/core/transfer_function.hpp"

namespace pvr {

class PreintegratedTable {
 public:
  // Bins across the transfer function's range (the step's error, the scalar's
  // nonlinearity along the ray, dwarfs this resolution), and the most the table
  // extends beyond it to cover the data's range, in bins of the same width.
  static constexpr int kFunctionBins = 128, kMaxBins = 384;
  struct Entry {
    float r, g, b, alpha;  // colour premultiplied by alpha
  };
  static_assert(sizeof(Entry) == 4 * sizeof(float), "lattice() reads entries as floats");

  // step: the stretch length in voxel units. The table spans the transfer
  // function's control points and, on the same lattice of scalars (so blocks
  // of a volume with other ranges agree where both reach), as much of
  // [data_lo, data_hi] as kMaxBins allows. Beyond it the transfer function's
  // end values are held, and a stretch reaching out there is split where it
  // leaves the table (stretch()).
  PreintegratedTable(const TransferFunction& tf, double step, double data_lo, double data_hi);

  // A full step from s_front to s_back: the nearest entry (the step's error,
  // the scalar's nonlinearity along the ray, dwarfs the table's resolution).
  Entry step(float s_front, float s_back) const {
    if (!(s_front >= lo_ && s_front <= hi_ && s_back >= lo_ && s_back <= hi_)) {
      if (s_front < lo_ && s_back < lo_) return below_;  // all in the held end value (often clear)
      if (s_front > hi_ && s_back > hi_) return above_;
      return stretch(s_front, s_back, 1.0f);
    }
    const int i = int((s_front - lo_) * scale_ + 0.5f), j = int((s_back - lo_) * scale_ + 0.5f);
    return entries_[std::size_t(i) * std::size_t(bins_) + std::size_t(j)];
  }
  // `fraction` of a step (the ends of a ray's runs), split at the table's ends:
  // the optical depth scales with the length, the colour per unit opacity is kept.
  Entry stretch(float s_front, float s_back, float fraction) const;

  // The entries' lattice, for lookups eight at a time (step()'s nearest entry).
  struct Lattice {
    const float* entries;  // four floats an entry, [front bin][back bin]
    int bins;
    float lo, hi, scale;
  };
  Lattice lattice() const { return {&entries_.front().r, bins_, lo_, hi_, scale_}; }

  std::size_t bytes() const { return entries_.size() * sizeof(Entry) + depth_.size() * sizeof(float); }

 private:
  // Bilinear within the table, for scalars in [lo_, hi_], over `fraction` of a step.
  Entry inside(float s_front, float s_back, float fraction) const;
  int bins_ = 0;  // per side
  float lo_ = 0, hi_ = 0, scale_ = 0;
  Entry below_{}, above_{};     // a whole step held at the first or the last control point
  std::vector<Entry> entries_;  // [front bin][back bin]
  std::vector<float> depth_;    // the entries' optical depths, for partial stretches
};

}  // namespace pvr
