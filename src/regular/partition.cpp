#include "pvr/regular/partition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "pvr/core/error.hpp"

namespace pvr {

const KnobTable<VolumePartitioning>& volume_partitioning_knobs() {
  using S = VolumePartitioning;
  static const KnobTable<S> table({
      choice_knob<S>({.name = "balance",
                      .help = "Partition: volumes content (full supervoxels, the default) or naive (equal volume)",
                      .stats = "balance"},
                     &S::balance, kVolumeBalanceNames),
      integer_knob<S>({.name = "balance-supervoxel", .help = "Supervoxel edge the partition balances"}, &S::supervoxel,
                      1, 1024),
  });
  return table;
}

namespace {

// Full counts of each supervoxel layer along axis inside [lo, hi).
std::vector<std::uint64_t> layer_counts(const SupervoxelGrid& grid, glm::ivec3 lo, glm::ivec3 hi, int axis) {
  std::vector<std::uint64_t> counts(std::size_t(hi[axis] - lo[axis]), 0);
  for (int z = lo.z; z < hi.z; ++z)
    for (int y = lo.y; y < hi.y; ++y)
      for (int x = lo.x; x < hi.x; ++x) {
        const glm::ivec3 c(x, y, z);
        if (grid.full(c)) ++counts[std::size_t(c[axis] - lo[axis])];
      }
  return counts;
}

void split(const SupervoxelGrid& grid, BspTree& tree, int node, int leaves, VolumeBalance balance) {
  if (leaves == 1) {
    tree.nodes[std::size_t(node)].leaf = int(tree.leaves.size());
    tree.leaves.push_back(node);
    return;
  }
  const glm::ivec3 lo = tree.nodes[std::size_t(node)].lo, hi = tree.nodes[std::size_t(node)].hi;
  const int lower_leaves = leaves / 2, upper_leaves = leaves - lower_leaves;
  // Longest axis in voxels; fall back to the next one where the box is one supervoxel thin.
  const glm::ivec3 extent = (hi - lo);
  int axes[3] = {0, 1, 2};
  std::sort(axes, axes + 3, [&](int a, int b) { return extent[a] > extent[b] || (extent[a] == extent[b] && a < b); });
  int axis = -1;
  for (int a : axes) {
    if (extent[a] >= 2) {
      axis = a;
      break;
    }
  }
  if (axis < 0) {
    throw InputError("cannot split a single supervoxel into " + std::to_string(leaves) +
                     " parts: use smaller supervoxels or fewer rendering ranks");
  }
  const std::vector<std::uint64_t> counts = layer_counts(grid, lo, hi, axis);
  const double fraction = double(lower_leaves) / double(leaves);
  std::uint64_t total = 0;
  for (auto c : counts) total += c;
  // Candidate cut after layer i (1 <= i < extent): measure of the lower side.
  int best_cut = lo[axis] + std::max(1, int(std::lround(fraction * extent[axis])));
  best_cut = std::min(best_cut, hi[axis] - 1);
  if (balance == VolumeBalance::Content && total > 0) {
    double best = std::numeric_limits<double>::infinity();
    std::uint64_t below = 0;
    for (int i = 1; i < extent[axis]; ++i) {
      below += counts[std::size_t(i - 1)];
      const double err = std::abs(double(below) - fraction * double(total));
      if (err < best) {
        best = err;
        best_cut = lo[axis] + i;
      }
    }
  }
  const int li = tree.split_node(node, axis, best_cut);
  for (int c : {li, li + 1}) {
    BspNode& child = tree.nodes[std::size_t(c)];
    child.full = grid.full_count_in(child.lo, child.hi);
  }
  split(grid, tree, li, lower_leaves, balance);
  split(grid, tree, li + 1, upper_leaves, balance);
}

}  // namespace

BspTree build_bsp(const SupervoxelGrid& grid, int leaves, VolumeBalance balance) {
  if (leaves < 1) throw InputError("a partition needs at least one leaf");
  BspTree tree;
  tree.supervoxel = grid.k();
  tree.dims = grid.volume_dims();
  BspNode root;
  root.hi = grid.counts();
  root.full = grid.full_count();
  tree.nodes.push_back(root);
  split(grid, tree, 0, leaves, balance);
  return tree;
}

std::uint64_t leaf_bytes(const BspTree& tree, int leaf, std::size_t bytes_per_voxel) {
  const glm::ivec3 lo = glm::max(tree.voxel_lo(leaf) - 1, glm::ivec3(0));
  const glm::ivec3 hi = glm::min(tree.voxel_hi(leaf) + 1, tree.dims - 1);
  const glm::ivec3 n = hi - lo + 1;
  return std::uint64_t(n.x) * std::uint64_t(n.y) * std::uint64_t(n.z) * bytes_per_voxel;
}

}  // namespace pvr
