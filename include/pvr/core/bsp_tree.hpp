#pragma once
// A binary space partition of a grid into axis-aligned boxes, one leaf per
// rendering rank. Renderers build it (regular/partition for volumes); the
// pipeline shapes its compositing tree after it and composites in its
// visibility order (core/view_order), without knowing what a leaf holds.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace pvr {

// A binary space partition of the supervoxel grid into axis-aligned boxes.
struct BspNode {
  glm::ivec3 lo{0}, hi{0};     // supervoxel box [lo, hi)
  int axis = -1;               // cut axis of an internal node, -1 for a leaf
  int cut = 0;                 // cut position, a supervoxel coordinate along axis (lo < cut < hi)
  int children[2] = {-1, -1};  // [lower side, upper side]
  int parent = -1;
  int leaf = -1;               // leaf number (0..leaves-1) for a leaf
  std::uint64_t full = 0;      // full supervoxels inside (a sub-mesh leaf: its tetrahedra)
  std::uint64_t vertices = 0;  // a sub-mesh leaf: the vertices its tetrahedra use (0 for volumes)
};

struct BspTree {
  std::vector<BspNode> nodes;  // nodes[0] is the root; children follow parents
  std::vector<int> leaves;     // node index of each leaf, in left-to-right order
  int supervoxel = 1;          // supervoxel edge the tree's coordinates are in
  glm::ivec3 dims{0};          // the volume's voxel dimensions

  // A leaf's sampled region in global voxel-index coordinates, [lo, hi] (the
  // upper face shared with a neighbour belongs to the neighbour).
  glm::ivec3 voxel_lo(int leaf) const;
  glm::ivec3 voxel_hi(int leaf) const;
  // Cuts `node` (a leaf so far) along `axis` at `cut`: appends its two children,
  // its box split there, and returns the lower one's index (the upper one follows).
  int split_node(int node, int axis, int cut);
  // Internal nodes in breadth-first order (the order compositing is virtualised in).
  std::vector<int> internal_breadth_first() const;
  // Max/min of the leaves' full counts (infinite when a leaf is empty and another is not).
  double imbalance() const;
};

}  // namespace pvr
