#pragma once
// Content-based load balancing (section 3.2): split the volume so that each
// rendering rank holds about the same number of *full* supervoxels, the work a
// presence-accelerated caster actually does. The equal-volume ("naive")
// partition stays for comparison.
#include <cstdint>
#include <string>
#include <vector>

#include "pvr/core/bsp_tree.hpp"
#include "pvr/core/enum_names.hpp"
#include "pvr/core/knob_table.hpp"
#include "pvr/regular/supervoxel_grid.hpp"

namespace pvr {

// What the cuts balance: the leaves' content (full supervoxels) or their volume.
enum class VolumeBalance { Content, Naive };
inline constexpr EnumNames<VolumeBalance, 2> kVolumeBalanceNames{
    "balance", {{{VolumeBalance::Content, "content"}, {VolumeBalance::Naive, "naive"}}}};

// How the pipeline cuts a volume into leaves.
struct VolumePartitioning {
  VolumeBalance balance = VolumeBalance::Content;
  int supervoxel = 2;  // the edge of the supervoxels it balances (finer than the casters': finer cuts)
};
// The knobs, in their wire order: balance, balance-supervoxel.
const KnobTable<VolumePartitioning>& volume_partitioning_knobs();

// Recursive cuts, always along the longest axis of the current box (in voxels),
// at the supervoxel layer that best splits the full count in proportion to the
// leaves on each side (Content), or the box's extent (Naive). Any leaf count
// works: n leaves split floor(n/2) : ceil(n/2). Throws InputError when the
// grid has fewer supervoxels than leaves along every axis of some box.
BspTree build_bsp(const SupervoxelGrid& grid, int leaves, VolumeBalance balance);

// Bytes a rendering rank needs for a leaf: its voxels as floats, with the one-voxel
// ghost layer interpolation and gradients read.
std::uint64_t leaf_bytes(const BspTree& tree, int leaf, std::size_t bytes_per_voxel = sizeof(float));

}  // namespace pvr
