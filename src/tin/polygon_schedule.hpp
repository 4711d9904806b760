#pragma once
// Greedy-Cuts' scheduling (internal to tin/): which polygon, and which of its
// nodes, the operations work on next. One polygon at a time, the smaller piece
// of a split first (like quicksort's recursion on the smaller half): the
// pending boundary stays near the domain's own, instead of a ragged front over
// the whole terrain. Within a polygon: its queued ears, then its queued bites,
// then once more the bites whose apexes were blocked (when the polygon changed
// since), and when nothing is left the operations of last resort (unstick).
#include <cstddef>
#include <deque>
#include <initializer_list>
#include <vector>

#include "polygon_set.hpp"

namespace pvr::tin_detail {

class PolygonSchedule {
 public:
  explicit PolygonSchedule(const PolygonSet& polys) : polys_(polys) {}

  // A polygon of the domain: every node's ear and bite are queued.
  void add_polygon(int id) {
    order_.push_back(id);
    int v = polys_.head(id);
    do {
      queue_ear(v), queue_bite(v);
      v = polys_.next(v);
    } while (v != polys_.head(id));
  }
  void queue_ear(int v) {
    if (!alive(v)) return;
    queues(polys_[v].polygon).ears.push_back(v);
    count_queued();
  }
  void queue_bite(int v) {
    if (!alive(v)) return;
    queues(polys_[v].polygon).bites.push_back(v);
    count_queued();
  }
  // A bite whose apex was blocked: tried again once the polygon has changed.
  void queue_retry(int v) { queues(polys_[v].polygon).retry.push_back(v); }
  // After a split of `old_id`: the piece with the new id is the smaller; it goes first.
  void schedule_pieces(int old_id, std::initializer_list<int> nodes) {
    for (int v : nodes)
      if (alive(v) && polys_[v].polygon != old_id) order_.push_back(polys_[v].polygon);
  }

  // Until every polygon is done: ops.try_ear(v) and ops.try_bite(v) (true when they
  // took a triangle), ops.unstick(head) when a polygon has nothing queued.
  template <class Operations>
  void run(Operations& ops) {
    while (!order_.empty()) {
      const int id = order_.back();
      if (!polys_.is_live_polygon(id)) {
        order_.pop_back();
        continue;
      }
      // No reference into queues_ is held across routed/try_ear/try_bite: they queue
      // work for other (possibly new) polygons, which grows queues_ and moves it.
      Queues& q = queues(id);
      if (!q.ears.empty()) {
        const int v = q.ears.back();
        q.ears.pop_back();
        if (routed(v, id, true) && ops.try_ear(v)) queues(id).progress = true;
      } else if (!q.bites.empty()) {
        const int v = q.bites.front();
        q.bites.pop_front();
        if (routed(v, id, false) && ops.try_bite(v)) queues(id).progress = true;
      } else if (!q.retry.empty() && q.progress) {
        q.bites.assign(q.retry.begin(), q.retry.end());  // their apexes were blocked; the polygon has changed since
        q.retry.clear();
        q.progress = false;
      } else {
        q.retry.clear();
        q.progress = true;
        ops.unstick(polys_.head(id));
      }
    }
  }

  std::size_t peak_entries() const { return peak_entries_; }

 private:
  struct Queues {
    std::vector<int> ears;
    std::deque<int> bites;
    std::vector<int> retry;
    bool progress = true;
  };

  bool alive(int v) const { return v >= 0 && polys_[v].alive; }
  Queues& queues(int polygon) {
    if (std::size_t(polygon) >= queues_.size()) queues_.resize(std::size_t(polygon) + 1);
    return queues_[std::size_t(polygon)];
  }
  void count_queued() {
    ++entries_;
    peak_entries_ = std::max(peak_entries_, entries_);
  }
  // A queued node may have moved to another piece since (splits relabel): it is
  // handed on there. True when it is for `polygon`.
  bool routed(int v, int polygon, bool ear) {
    --entries_;
    if (!alive(v)) return false;
    if (polys_[v].polygon == polygon) return true;
    if (ear) queue_ear(v);
    else queue_bite(v);
    return false;
  }

  const PolygonSet& polys_;
  std::vector<Queues> queues_;  // by polygon id
  std::vector<int> order_;      // polygons to work on, the top first
  std::size_t entries_ = 0, peak_entries_ = 0;
};

}  // namespace pvr::tin_detail
