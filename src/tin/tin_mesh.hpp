#pragma once
// A TIN with its topology (internal to tin/), for the passes that edit a
// finished TIN (decimation, edge flips): shared vertices, and for each edge of
// each triangle the neighbour across it. Triangles are kept in slots that are
// recycled, so a vertex removal reuses the slots of the star it replaces.
#include <array>
#include <cstdint>
#include <vector>

#include "polygon_set.hpp"
#include "pvr/tin/tin.hpp"

namespace pvr::tin_detail {

class TinMesh {
 public:
  static constexpr int kNone = -1;

  // From triangles given by their corners (counter-clockwise), as the
  // simplifiers emit them. link() numbers vertices and triangles along a
  // Z-order curve (neighbours in space are neighbours in memory, which halves
  // the passes' cache misses), links the edges shared by two triangles; the
  // others are the domain's boundary.
  void add_triangle(P a, P b, P c) { pending_.push_back({a, b, c}); }
  void link();  // after the last add_triangle

  Tin to_tin() const;  // live triangles, vertices numbered in first use

  int vertex_count() const { return int(position_.size()); }
  std::size_t triangle_count() const { return live_; }
  std::size_t slot_count() const { return corners_.size(); }
  bool alive(int t) const { return corners_[t][0] != kNone; }
  P position(int v) const { return position_[v]; }
  int corner(int t, int i) const { return corners_[t][i]; }
  // The triangle across edge i (corner i -> corner i+1) of t, and which of its edges it is: 3 * t' + i'.
  int across(int t, int i) const { return across_[t][i]; }
  int triangles_at(int v) const { return triangles_at_[v]; }  // how many triangles use v
  int some_triangle(int v) const { return some_triangle_[v]; }

  // The star of v, counter-clockwise: its triangles, and their corners other
  // than v (the link). For an inner vertex the link closes (first == last not
  // repeated); for one on the boundary it runs from the boundary edge v -> link[0]
  // to link.back() -> v. False when v's triangles are not one fan (a pinch,
  // where two parts of the domain touch at v): such a vertex is left alone.
  struct Star {
    std::vector<int> triangles;
    std::vector<int> link;
    std::vector<int> outside;  // for link edge k -> k+1: the half-edge across it (3t+i), or kNone
    bool boundary = false;
  };
  bool star(int v, Star& out) const;

  // Replace the star's triangles (v loses all of them) with `triangles`, each
  // three indices into star.link, counter-clockwise, together tiling the link
  // polygon. The link's outer edges are relinked to their old neighbours.
  // Returns the new triangles' slots.
  std::vector<int> replace_star(const Star& star, const std::vector<std::array<int, 3>>& triangles);

  // Flip the edge i of t: (a, b, c) + (b, a, d) -> (a, d, c) + (d, b, c). The
  // caller checks that the quadrilateral is strictly convex. Returns the two slots.
  std::array<int, 2> flip(int t, int i);

  std::size_t memory_bytes() const;

 private:
  int new_slot();
  void free_slot(int t);
  void set_across(int t, int i, int half_edge);

  std::vector<P> position_;
  std::vector<std::array<int, 3>> corners_;
  std::vector<std::array<int, 3>> across_;
  std::vector<int> triangles_at_, some_triangle_;
  std::vector<int> free_slots_;
  std::size_t live_ = 0;
  std::vector<std::array<P, 3>> pending_;  // added, not linked yet
};

}  // namespace pvr::tin_detail
