#pragma once
// The untriangulated polygons of Greedy-Cuts: disjoint simple polygons as
// circular doubly linked lists of vertex nodes (counter-clockwise, interior on
// the left), with a bucket grid over their edges so that "which vertices and
// edges lie near this triangle" costs what is near, not the polygon's length.
// Nodes are recycled, so memory follows the live boundary, not the output.
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/glm.hpp>

namespace pvr::tin_detail {

using P = glm::ivec2;

struct Box {
  P lo, hi;  // closed, in grid coordinates
};

class PolygonSet {
 public:
  struct Node {
    P p{};
    int prev = -1, next = -1, polygon = -1;
    bool alive = false;
    P indexed_from{}, indexed_to{};  // the edge as it is filed in the buckets
  };

  PolygonSet(int width, int height);

  // For what its user keeps per node (Greedy-Cuts' memory of failed tests):
  // told when a node is (re)allocated, and when split() moves a node's edge to a
  // new node (the edge p -> next(p) becomes q -> next(q); p gets a new edge).
  struct NodeListener {
    std::function<void(int node)> allocated;
    std::function<void(int from, int to)> edge_moved;
  };
  void set_listener(NodeListener listener) { listener_ = std::move(listener); }

  // A counter-clockwise loop of at least 3 distinct grid points; returns its polygon id.
  int add_polygon(const std::vector<P>& loop);

  Node& operator[](int i) { return nodes_[std::size_t(i)]; }
  const Node& operator[](int i) const { return nodes_[std::size_t(i)]; }
  int next(int v) const { return nodes_[std::size_t(v)].next; }
  int prev(int v) const { return nodes_[std::size_t(v)].prev; }
  P at(int v) const { return nodes_[std::size_t(v)].p; }

  // A new vertex on edge v -> next(v); returns its node.
  int insert_after(int v, P p);
  // Drops v (its neighbours are joined). When only two vertices would remain,
  // the polygon is gone and all its nodes are freed.
  void remove(int v);
  // Cuts the triangle (a, next(a), p) off the polygon of a and p (p a vertex of
  // it, not a or next(a)): the rest falls into the pieces b..p and p..a. Pieces
  // with two vertices vanish. Returns the node that now stands for p in the
  // piece p..a (or -1 when that piece vanished).
  int split(int a, int p);

  // Frees the whole polygon of v (one left with no area).
  void discard(int v) { free_loop(v); }

  std::size_t peak_nodes() const { return peak_nodes_; }
  std::size_t peak_bytes() const;  // nodes and bucket entries at their peak
  bool is_live_polygon(int id) const {
    return id >= 0 && std::size_t(id) < heads_.size() && heads_[std::size_t(id)] >= 0;
  }
  int head(int polygon) const { return heads_[std::size_t(polygon)]; }

  // Calls f(node) once for every edge (node -> next) of `polygon` whose bucket
  // cells meet the box: every vertex in the box and every edge crossing it is visited.
  template <class F>
  void for_each_edge_near(const Box& box, int polygon, F&& f) {
    ++stamp_;
    const P c0 = cell_of(box.lo), c1 = cell_of(box.hi);
    for (int cy = c0.y; cy <= c1.y; ++cy)
      for (int cx = c0.x; cx <= c1.x; ++cx)
        for (int v : buckets_[std::size_t(cy) * std::size_t(cells_x_) + std::size_t(cx)]) {
          Node& n = nodes_[std::size_t(v)];
          if (n.polygon != polygon || stamps_[std::size_t(v)] == stamp_) continue;
          stamps_[std::size_t(v)] = stamp_;
          f(v);
        }
  }

  // The node of `polygon` at grid point p, or -1.
  int node_at(int polygon, P p);

 private:
  int allocate(P p, int polygon);
  void release(int v);
  void file_edge(int v);  // into the buckets its segment passes
  void unfile_edge(int v);
  void refile_edge(int v) {
    unfile_edge(v);
    file_edge(v);
  }
  template <class F>
  void for_each_cell_of_segment(P a, P b, F&& f) const;
  P cell_of(P p) const;
  // Gives the smaller of the two loops through a and b a new polygon id.
  void relabel_smaller(int a, int b, int old_id);
  void free_loop(int v);
  int new_polygon_id(int head);

  static constexpr int kCell = 16;
  int cells_x_ = 1, cells_y_ = 1;
  std::vector<Node> nodes_;
  std::vector<int> free_;
  std::vector<std::vector<int>> buckets_;
  std::vector<std::uint32_t> stamps_;
  std::uint32_t stamp_ = 0;
  std::vector<int> heads_;  // polygon id -> a live node, or -1
  std::vector<int> free_ids_;
  std::size_t live_nodes_ = 0, peak_nodes_ = 0;
  NodeListener listener_;
  std::size_t filed_entries_ = 0, peak_entries_ = 0;
};

}  // namespace pvr::tin_detail
