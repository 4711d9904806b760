#include "pvr/regular/partition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "pvr/core/error.hpp"

namespace pvr {

std::vector<std::uint64_t> slab_counts(const SupervoxelGrid& grid, int axis) {
  const glm::ivec3 n = grid.counts();
  std::vector<std::uint64_t> counts(std::size_t(n[axis]), 0);
  for (int z = 0; z < n.z; ++z)
    for (int y = 0; y < n.y; ++y)
      for (int x = 0; x < n.x; ++x) {
        const glm::ivec3 c(x, y, z);
        if (grid.full(c)) ++counts[std::size_t(c[axis])];
      }
  return counts;
}

std::vector<std::size_t> content_slab_partition(const std::vector<std::uint64_t>& counts, int parts) {
  const std::size_t n = counts.size();
  if (parts < 1) throw InputError("a partition needs at least one part");
  if (std::size_t(parts) > n) {
    throw InputError("cannot split " + std::to_string(n) + " slabs into " + std::to_string(parts) + " parts");
  }
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + double(counts[i]);
  const double mean = prefix[n] / parts;
  const auto cost = [&](std::size_t a, std::size_t b) {  // squared deviation of range [a, b)
    const double d = prefix[b] - prefix[a] - mean;
    return d * d;
  };
  // best[p][i]: least cost of splitting the first i slabs into p non-empty ranges.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> best(std::size_t(parts) + 1, std::vector<double>(n + 1, kInf));
  std::vector<std::vector<std::size_t>> from(std::size_t(parts) + 1, std::vector<std::size_t>(n + 1, 0));
  best[0][0] = 0.0;
  for (std::size_t p = 1; p <= std::size_t(parts); ++p) {
    for (std::size_t i = p; i <= n; ++i) {
      for (std::size_t j = p - 1; j < i; ++j) {
        if (best[p - 1][j] == kInf) continue;
        const double c = best[p - 1][j] + cost(j, i);
        if (c < best[p][i]) {
          best[p][i] = c;
          from[p][i] = j;
        }
      }
    }
  }
  std::vector<std::size_t> bounds(std::size_t(parts) + 1);
  bounds[std::size_t(parts)] = n;
  for (std::size_t p = std::size_t(parts); p > 0; --p) bounds[p - 1] = from[p][bounds[p]];
  return bounds;
}

std::vector<std::size_t> naive_slab_partition(std::size_t slabs, int parts) {
  if (parts < 1 || std::size_t(parts) > slabs) {
    throw InputError("cannot split " + std::to_string(slabs) + " slabs into " + std::to_string(parts) + " parts");
  }
  std::vector<std::size_t> bounds(std::size_t(parts) + 1, 0);
  for (int p = 0; p < parts; ++p) {
    const std::size_t size = slabs / std::size_t(parts) + (std::size_t(p) < slabs % std::size_t(parts) ? 1 : 0);
    bounds[std::size_t(p) + 1] = bounds[std::size_t(p)] + size;
  }
  return bounds;
}

std::vector<std::uint64_t> range_sums(const std::vector<std::uint64_t>& counts, const std::vector<std::size_t>& bounds) {
  std::vector<std::uint64_t> sums;
  for (std::size_t i = 0; i + 1 < bounds.size(); ++i) {
    std::uint64_t s = 0;
    for (std::size_t j = bounds[i]; j < bounds[i + 1]; ++j) s += counts[j];
    sums.push_back(s);
  }
  return sums;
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

void split(const SupervoxelGrid& grid, BspTree& tree, int node, int leaves, Balance balance) {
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
  if (balance == Balance::Content && total > 0) {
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

BspTree build_bsp(const SupervoxelGrid& grid, int leaves, Balance balance) {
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
