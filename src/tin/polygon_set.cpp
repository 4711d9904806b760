#include "polygon_set.hpp"

#include <algorithm>
#include <cmath>

#include "pvr/core/error.hpp"

namespace pvr::tin_detail {

PolygonSet::PolygonSet(int width, int height)
    : cells_x_(std::max(1, width / kCell + 1)),
      cells_y_(std::max(1, height / kCell + 1)),
      buckets_(std::size_t(cells_x_) * std::size_t(cells_y_)) {}

P PolygonSet::cell_of(P p) const {
  return {std::clamp(p.x / kCell, 0, cells_x_ - 1), std::clamp(p.y / kCell, 0, cells_y_ - 1)};
}

// Every cell the closed segment a-b meets, band of cell rows by band: within a
// band the segment's x extent is exact up to rounding, widened by a hair.
template <class F>
void PolygonSet::for_each_cell_of_segment(P a, P b, F&& f) const {
  const int y0 = std::min(a.y, b.y), y1 = std::max(a.y, b.y);
  const int r0 = cell_of({0, y0}).y, r1 = cell_of({0, y1}).y;
  for (int r = r0; r <= r1; ++r) {
    double xa, xb;
    if (a.y == b.y) {
      xa = std::min(a.x, b.x), xb = std::max(a.x, b.x);
    } else {
      const double lo = std::max<double>(y0, double(r) * kCell), hi = std::min<double>(y1, double(r + 1) * kCell);
      const auto x_at = [&](double y) { return a.x + (b.x - a.x) * (y - a.y) / double(b.y - a.y); };
      xa = std::min(x_at(lo), x_at(hi)), xb = std::max(x_at(lo), x_at(hi));
    }
    const int c0 = std::clamp(int(std::floor((xa - 1e-7) / kCell)), 0, cells_x_ - 1);
    const int c1 = std::clamp(int(std::floor((xb + 1e-7) / kCell)), 0, cells_x_ - 1);
    for (int c = c0; c <= c1; ++c) f(std::size_t(r) * std::size_t(cells_x_) + std::size_t(c));
  }
}

void PolygonSet::file_edge(int v) {
  Node& n = nodes_[std::size_t(v)];
  n.indexed_from = n.p;
  n.indexed_to = nodes_[std::size_t(n.next)].p;
  for_each_cell_of_segment(n.indexed_from, n.indexed_to, [&](std::size_t cell) {
    buckets_[cell].push_back(v);
    ++filed_entries_;
  });
  peak_entries_ = std::max(peak_entries_, filed_entries_);
}

void PolygonSet::unfile_edge(int v) {
  const Node& n = nodes_[std::size_t(v)];
  for_each_cell_of_segment(n.indexed_from, n.indexed_to, [&](std::size_t cell) {
    auto& bucket = buckets_[cell];
    const auto it = std::find(bucket.begin(), bucket.end(), v);
    if (it != bucket.end()) {
      *it = bucket.back();
      bucket.pop_back();
      --filed_entries_;
    }
  });
}

int PolygonSet::allocate(P p, int polygon) {
  int v;
  if (!free_.empty()) {
    v = free_.back();
    free_.pop_back();
  } else {
    v = int(nodes_.size());
    nodes_.emplace_back();
    stamps_.push_back(0);
  }
  Node& n = nodes_[std::size_t(v)];
  n = Node{};
  n.p = p;
  n.polygon = polygon;
  n.alive = true;
  if (listener_.allocated) listener_.allocated(v);
  ++live_nodes_;
  peak_nodes_ = std::max(peak_nodes_, live_nodes_);
  return v;
}

void PolygonSet::release(int v) {
  nodes_[std::size_t(v)].alive = false;
  nodes_[std::size_t(v)].polygon = -1;
  free_.push_back(v);
  --live_nodes_;
}

int PolygonSet::add_polygon(const std::vector<P>& loop) {
  if (loop.size() < 3) throw Error("greedy-cuts: a polygon needs 3 vertices");
  const int id = new_polygon_id(-1);
  std::vector<int> ids;
  ids.reserve(loop.size());
  for (P p : loop) ids.push_back(allocate(p, id));
  for (std::size_t i = 0; i < ids.size(); ++i) {
    nodes_[std::size_t(ids[i])].next = ids[(i + 1) % ids.size()];
    nodes_[std::size_t(ids[i])].prev = ids[(i + ids.size() - 1) % ids.size()];
  }
  for (int v : ids) file_edge(v);
  heads_[std::size_t(id)] = ids[0];
  return id;
}

int PolygonSet::insert_after(int v, P p) {
  const int w = nodes_[std::size_t(v)].next;
  const int u = allocate(p, nodes_[std::size_t(v)].polygon);
  nodes_[std::size_t(u)].prev = v;
  nodes_[std::size_t(u)].next = w;
  nodes_[std::size_t(v)].next = u;
  nodes_[std::size_t(w)].prev = u;
  refile_edge(v);
  file_edge(u);
  return u;
}

void PolygonSet::free_loop(int v) {
  const int id = nodes_[std::size_t(v)].polygon;
  int u = v;
  do {
    const int next = nodes_[std::size_t(u)].next;
    unfile_edge(u);
    release(u);
    u = next;
  } while (u != v);
  if (id >= 0 && heads_[std::size_t(id)] >= 0) {
    heads_[std::size_t(id)] = -1;
    free_ids_.push_back(id);
  }
}

void PolygonSet::remove(int v) {
  Node& n = nodes_[std::size_t(v)];
  const int a = n.prev, b = n.next, id = n.polygon;
  if (nodes_[std::size_t(b)].next == a) {  // a triangle: nothing is left
    free_loop(v);
    return;
  }
  unfile_edge(v);
  nodes_[std::size_t(a)].next = b;
  nodes_[std::size_t(b)].prev = a;
  refile_edge(a);
  if (heads_[std::size_t(id)] == v) heads_[std::size_t(id)] = a;
  release(v);
}

int PolygonSet::split(int a, int p) {
  const int id = nodes_[std::size_t(a)].polygon;
  const int b = nodes_[std::size_t(a)].next, p_next = nodes_[std::size_t(p)].next;
  // Piece b..p closes with p -> b; piece p'..a closes with a -> p'.
  const int q = allocate(nodes_[std::size_t(p)].p, id);
  if (listener_.edge_moved) listener_.edge_moved(p, q);  // q's edge is p's old edge p -> p_next
  nodes_[std::size_t(p)].next = b;
  nodes_[std::size_t(b)].prev = p;
  nodes_[std::size_t(q)].next = p_next;
  nodes_[std::size_t(p_next)].prev = q;
  nodes_[std::size_t(a)].next = q;
  nodes_[std::size_t(q)].prev = a;
  refile_edge(p);
  refile_edge(a);
  file_edge(q);
  heads_[std::size_t(id)] = p;
  relabel_smaller(p, q, id);
  // Pieces of two vertices have no area.
  int result = q;
  if (nodes_[std::size_t(nodes_[std::size_t(q)].next)].next == q) {
    free_loop(q);
    result = -1;
  }
  if (nodes_[std::size_t(nodes_[std::size_t(p)].next)].next == p) free_loop(p);
  return result;
}

void PolygonSet::relabel_smaller(int a, int b, int old_id) {
  // Walk both loops in step: the first to close is the smaller one.
  int u = a, w = b;
  int smaller = -1;
  while (true) {
    u = nodes_[std::size_t(u)].next;
    w = nodes_[std::size_t(w)].next;
    if (u == a) {
      smaller = a;
      break;
    }
    if (w == b) {
      smaller = b;
      break;
    }
  }
  const int id = new_polygon_id(smaller);
  int v = smaller;
  do {
    nodes_[std::size_t(v)].polygon = id;
    v = nodes_[std::size_t(v)].next;
  } while (v != smaller);
  heads_[std::size_t(old_id)] = smaller == a ? b : a;
}

int PolygonSet::new_polygon_id(int head) {
  if (!free_ids_.empty()) {
    const int id = free_ids_.back();
    free_ids_.pop_back();
    heads_[std::size_t(id)] = head;
    return id;
  }
  heads_.push_back(head);
  return int(heads_.size()) - 1;
}

int PolygonSet::node_at(int polygon, P p) {
  int found = -1;
  for_each_edge_near({p, p}, polygon, [&](int v) {
    if (nodes_[std::size_t(v)].p == p) found = v;
  });
  return found;
}

std::size_t PolygonSet::peak_bytes() const {
  return peak_nodes_ * sizeof(Node) + peak_entries_ * sizeof(int) + buckets_.size() * sizeof(std::vector<int>);
}

}  // namespace pvr::tin_detail
