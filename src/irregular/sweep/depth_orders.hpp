#pragma once
// The 2-D sweep along a scanline (internal to irregular/): the segments that
// cover each pixel, front to back. Every depth order has one interface,
//
//   template <class Shade> void sweep_row(const std::vector<Segment>& segments,
//                                         std::vector<ActiveTet>& active, int width, Shade&& shade);
//
// which calls shade(pixel, next) for each pixel some segment covers, where
// next(const Segment*& s, double& w, double& q) yields its segments in depth
// order with their depth and attribute at the pixel (false after the last).
// Templates rather than virtual calls: next runs once per segment per pixel,
// the caster's innermost loop. The sweep holds one of them (DepthOrders).
#include <algorithm>
#include <cstdint>
#include <memory_resource>
#include <set>
#include <variant>
#include <vector>

#include "pvr/irregular/sweep/mesh_camera.hpp"
#include "sweep_types.hpp"

namespace pvr::sweep_detail {

// Segments by a pixel of theirs (Segment::first or ::last), a counting sort:
// pixel i's are order[bucket[i - lo] .. bucket[i - lo + 1]).
class SegmentBuckets {
 public:
  void sort(const std::vector<Segment>& segments, int Segment::*pixel, int lo, int hi) {
    bucket.assign(std::size_t(hi - lo + 2), 0);
    for (const Segment& s : segments) ++bucket[std::size_t(s.*pixel - lo + 1)];
    for (std::size_t i = 1; i < bucket.size(); ++i) bucket[i] += bucket[i - 1];
    order.resize(segments.size());
    fill_ = bucket;
    for (std::uint32_t s = 0; s < segments.size(); ++s) order[fill_[std::size_t(segments[s].*pixel - lo)]++] = s;
  }
  // The pixels the segments cover, lo..hi (lo > hi: none), bucketed by their first.
  std::pair<int, int> sort_by_first_pixel(const std::vector<Segment>& segments, int width) {
    int lo = width, hi = -1;
    for (const Segment& s : segments) lo = std::min(lo, s.first), hi = std::max(hi, s.last);
    sort(segments, &Segment::first, lo, hi);
    return {lo, hi};
  }
  std::size_t bytes() const {
    return (order.capacity() + bucket.capacity() + fill_.capacity()) * sizeof(std::uint32_t);
  }

  std::vector<std::uint32_t> order, bucket;

 private:
  std::vector<std::uint32_t> fill_;
};

// DepthOrder::Incremental and ::Coherent: the previous pixel's depth order is
// kept; segments that end are dropped, those that start are sorted and placed
// by a galloping search from where the previous one went — a merge when many
// start at once (segments do not cross, so the survivors keep their order).
// Coherent starts each face's search where it was placed on the previous
// scanline. Depths and attributes are evaluated only for the segments a ray
// reaches before it is terminated.
class IncrementalDepthOrder {
 public:
  explicit IncrementalDepthOrder(bool coherent = false) : coherent_(coherent) {}

  template <class Shade>
  void sweep_row(const std::vector<Segment>& segments, std::vector<ActiveTet>& active, int width, Shade&& shade) {
    live_.clear();
    if (segments.empty()) return;
    const auto [lo, hi] = first_.sort_by_first_pixel(segments, width);
    const auto less = [&](const Live& a, const Live& b) {
      ++comparisons_;
      return in_front(segments[a.segment], segments[b.segment]);
    };
    for (int i = lo; i <= hi; ++i) {
      const double px = MeshCamera::sample_x(i);
      std::size_t kept = 0;
      for (const Live& e : live_)
        if (e.last >= i) live_[kept++] = e;
      live_.resize(kept);
      const std::uint32_t b0 = first_.bucket[std::size_t(i - lo)], b1 = first_.bucket[std::size_t(i - lo + 1)];
      if (b1 > b0) {
        fresh_.clear();
        for (std::uint32_t k = b0; k < b1; ++k) fresh_.push_back({first_.order[k], segments[first_.order[k]].last});
        sort_fresh(segments, px, less);
        merged_.clear();
        auto from = live_.begin();
        for (const Live& f : fresh_) {
          std::vector<Live>::iterator at;
          if (coherent_) {  // only then is the active record read: it is far from the segments in memory
            const Segment& fs = segments[f.segment];
            std::uint32_t& place = active[fs.slot].place[fs.k];
            // The place last scanline, in this scanline's list (merged_ holds what
            // precedes `from`); a face new to the list starts where the previous fresh one went.
            const std::ptrdiff_t guess =
                place == kNoPlace ? 0
                                  : std::max<std::ptrdiff_t>(0, std::ptrdiff_t(place) - std::ptrdiff_t(merged_.size()));
            at = gallop(from, live_.end(), f, guess, less);
            place = std::uint32_t(merged_.size() + std::size_t(at - from));
          } else {  // searched outwards from where the previous fresh segment went: O(log distance), a merge when many
                    // start
            at = gallop(from, live_.end(), f, 0, less);
          }
          merged_.insert(merged_.end(), from, at);
          merged_.push_back(f);
          from = at;
        }
        merged_.insert(merged_.end(), from, live_.end());
        live_.swap(merged_);
      }
      if (live_.empty()) continue;
      std::size_t k = 0;
      shade(i, [&](const Segment*& s, double& w, double& q) {
        if (k == live_.size()) return false;
        s = &segments[live_[k++].segment];
        w = s->w(px);
        q = s->q(px);
        return true;
      });
    }
  }

  std::uint64_t comparisons() const { return comparisons_; }
  std::size_t bytes() const {
    return first_.bytes() + (live_.capacity() + merged_.capacity() + fresh_.capacity()) * sizeof(Live) +
           keyed_.capacity() * sizeof(Keyed);
  }

 private:
  struct Live {
    std::uint32_t segment;
    int last;  // its last pixel, kept here so dropping ended segments reads no Segment
  };

  // The segments starting at a pixel in depth order: first by their depth at
  // its sample (cheap keys, no segment read per comparison), then an insertion
  // sort by the comparator itself, which only moves the near-ties the keys may
  // have rounded the wrong way (segments sharing a starting point).
  template <class Less>
  void sort_fresh(const std::vector<Segment>& segments, double px, Less&& less) {
    if (fresh_.size() < 2) return;
    keyed_.clear();
    for (const Live& f : fresh_) keyed_.push_back({segments[f.segment].w(px), f});
    std::sort(keyed_.begin(), keyed_.end(), [](const Keyed& a, const Keyed& b) { return a.w < b.w; });
    for (std::size_t j = 0; j < keyed_.size(); ++j) {
      const Live f = keyed_[j].live;
      std::size_t at = j;
      for (; at > 0 && less(f, fresh_[at - 1]); --at) fresh_[at] = fresh_[at - 1];
      fresh_[at] = f;
    }
  }

  // lower_bound in [from, end) searched outwards from a guess (an offset from
  // `from`), in O(log distance) comparisons.
  template <class Less>
  static std::vector<Live>::iterator gallop(std::vector<Live>::iterator from, std::vector<Live>::iterator end,
                                            const Live& f, std::ptrdiff_t guess, Less&& less) {
    const std::ptrdiff_t size = end - from;
    const std::ptrdiff_t at = std::min(guess, size);
    std::ptrdiff_t lo, hi, step = 1;
    if (at < size && less(from[at], f)) {  // the place is right of `at`
      lo = at + 1;
      while (lo + step - 1 < size && less(from[lo + step - 1], f)) lo += step, step *= 2;
      hi = std::min(size, lo + step - 1);
    } else {  // at `at` or left of it
      hi = at;
      while (hi - step >= 0 && !less(from[hi - step], f)) hi -= step, step *= 2;
      lo = std::max<std::ptrdiff_t>(0, hi - step + 1);
    }
    return std::lower_bound(from + lo, from + hi, f, less);
  }

  struct Keyed {
    double w;
    Live live;
  };

  bool coherent_;
  SegmentBuckets first_;
  std::vector<Live> live_, fresh_, merged_;
  std::vector<Keyed> keyed_;
  std::uint64_t comparisons_ = 0;
};

// DepthOrder::Tree, the dissertation's sweep status: a balanced tree of the
// segments covering the pixel, entered at their first pixel, left after their last.
class TreeDepthOrder {
 public:
  TreeDepthOrder() : tree_(Less{this}, &pool_) {}
  TreeDepthOrder(const TreeDepthOrder&) = delete;  // the tree's order and nodes point into this
  TreeDepthOrder& operator=(const TreeDepthOrder&) = delete;

  template <class Shade>
  void sweep_row(const std::vector<Segment>& segments, std::vector<ActiveTet>&, int width, Shade&& shade) {
    tree_.clear();
    if (segments.empty()) return;
    segments_ = &segments;
    const auto [lo, hi] = first_.sort_by_first_pixel(segments, width);
    last_.sort(segments, &Segment::last, lo, hi);  // removals after their last pixel
    where_.resize(segments.size());
    for (int i = lo; i <= hi; ++i) {
      const double px = MeshCamera::sample_x(i);
      for (std::uint32_t k = first_.bucket[std::size_t(i - lo)]; k < first_.bucket[std::size_t(i - lo + 1)]; ++k)
        where_[first_.order[k]] = tree_.insert(first_.order[k]).first;
      if (!tree_.empty()) {
        auto it = tree_.begin();
        shade(i, [&](const Segment*& s, double& w, double& q) {
          if (it == tree_.end()) return false;
          s = &segments[*it];
          w = s->w(px);
          q = s->q(px);
          ++it;
          return true;
        });
      }
      for (std::uint32_t k = last_.bucket[std::size_t(i - lo)]; k < last_.bucket[std::size_t(i - lo + 1)]; ++k)
        tree_.erase(where_[last_.order[k]]);
    }
  }

  std::uint64_t comparisons() const { return comparisons_; }
  std::size_t bytes() const {
    return first_.bytes() + last_.bytes() + where_.capacity() * sizeof(Tree::iterator) + tree_.size() * kTreeNodeBytes;
  }

 private:
  static constexpr std::size_t kTreeNodeBytes = 48;  // a red-black node of a set of 32-bit ids
  struct Less {
    TreeDepthOrder* order;
    bool operator()(std::uint32_t a, std::uint32_t b) const {
      ++order->comparisons_;
      return in_front((*order->segments_)[a], (*order->segments_)[b]);
    }
  };
  using Tree = std::pmr::set<std::uint32_t, Less>;

  const std::vector<Segment>* segments_ = nullptr;
  SegmentBuckets first_, last_;
  std::pmr::unsynchronized_pool_resource pool_;
  Tree tree_;
  std::vector<Tree::iterator> where_;
  std::uint64_t comparisons_ = 0;
};

using DepthOrders = std::variant<IncrementalDepthOrder, TreeDepthOrder>;

}  // namespace pvr::sweep_detail
