#pragma once
// Content-based load balancing (section 3.2): split the volume so that each
// rendering rank holds about the same number of *full* supervoxels, the work a
// presence-accelerated caster actually does. The equal-volume ("naive")
// partitions stay for comparison.
#include <cstdint>
#include <string>
#include <vector>

#include "pvr/core/bsp_tree.hpp"
#include "pvr/regular/supervoxel_grid.hpp"

namespace pvr {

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

// Recursive cuts, always along the longest axis of the current box (in voxels),
// at the supervoxel layer that best splits the full count in proportion to the
// leaves on each side (Content), or the box's extent (Naive). Any leaf count
// works: n leaves split floor(n/2) : ceil(n/2). Throws InputError when the
// grid has fewer supervoxels than leaves along every axis of some box.
BspTree build_bsp(const SupervoxelGrid& grid, int leaves, Balance balance);

// Bytes a rendering rank needs for a leaf: its voxels as floats, with the one-voxel
// ghost layer interpolation and gradients read.
std::uint64_t leaf_bytes(const BspTree& tree, int leaf, std::size_t bytes_per_voxel = sizeof(float));

}  // namespace pvr
