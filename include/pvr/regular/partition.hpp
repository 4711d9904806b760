#pragma once
// Content-based load balancing (section 3.2): split the volume so that each
// rendering rank holds about the same number of *full* supervoxels, the work a
// presence-accelerated caster actually does. The equal-volume ("naive")
// partitions stay for comparison.
#include <cstdint>
#include <string>
#include <vector>

#include "pvr/regular/supervoxel_grid.hpp"

namespace pvr {

enum class Balance { Content, Naive };
std::string to_string(Balance b);

// Full-supervoxel count of each supervoxel layer along `axis`.
std::vector<std::uint64_t> slab_counts(const SupervoxelGrid& grid, int axis);

// Splits `counts` into `parts` contiguous ranges minimising the sum of squared
// deviations of the range sums from their mean (exact dynamic programming,
// O(parts n^2)). Returns parts + 1 boundaries: range i is [b[i], b[i+1]).
std::vector<std::size_t> content_slab_partition(const std::vector<std::uint64_t>& counts, int parts);
// Equal numbers of slabs (the first ranges get the remainder).
std::vector<std::size_t> naive_slab_partition(std::size_t slabs, int parts);
// Range sums of a partition.
std::vector<std::uint64_t> range_sums(const std::vector<std::uint64_t>& counts, const std::vector<std::size_t>& bounds);

// A binary space partition of the supervoxel grid into axis-aligned boxes.
struct BspNode {
  glm::ivec3 lo{0}, hi{0};  // supervoxel box [lo, hi)
  int axis = -1;            // cut axis of an internal node, -1 for a leaf
  int cut = 0;              // cut position, a supervoxel coordinate along axis (lo < cut < hi)
  int children[2] = {-1, -1};  // [lower side, upper side]
  int parent = -1;
  int leaf = -1;            // leaf number (0..leaves-1) for a leaf
  std::uint64_t full = 0;   // full supervoxels inside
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
  // Internal nodes in breadth-first order (the order compositing is virtualised in).
  std::vector<int> internal_breadth_first() const;
  // Max/min of the leaves' full counts (infinite when a leaf is empty and another is not).
  double imbalance() const;
};

// Recursive cuts, always along the longest axis of the current box (in voxels),
// at the supervoxel layer that best splits the full count in proportion to the
// leaves on each side (Content), or the box's extent (Naive). Any leaf count
// works: n leaves split floor(n/2) : ceil(n/2). Throws InputError when the
// grid has fewer supervoxels than leaves along every axis of some box.
BspTree build_bsp(const SupervoxelGrid& grid, int leaves, Balance balance);

// Bytes a rendering rank needs for a leaf: its voxels as floats, with the one-voxel
// ghost layer interpolation and gradients read.
std::uint64_t leaf_bytes(const BspTree& tree, int leaf);

}  // namespace pvr
