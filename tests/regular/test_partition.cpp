// Content-based load balancing (section 3.2).
#include <gtest/gtest.h>

#include "pvr/core/transfer_table.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/regular/partition.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

SupervoxelGrid neghip_grid(int k) {
  static const Volume v = read_volume(test::shared_data("volumes/neghip.slc"));
  const TransferFunction tf = TransferFunction::read_file(std::string(PVR_SOURCE_DIR) + "/data/tf/neghip.tf");
  const TransferTable table(tf, 0.5, ExponentialModel::Exact);
  SupervoxelGrid grid(v, k);
  grid.classify([&](float lo, float hi) { return table.opacity_nonzero_in(lo, hi); });
  return grid;
}

TEST(BspPartition, ContentBalancesNeghipWhereNaiveDoesNot) {
  // Balanced on supervoxels of 2 (the pipeline's default balancing grid): the
  // cuts fall on 2-voxel layers. On 4-voxel layers the best is 1.25.
  const SupervoxelGrid grid = neghip_grid(2);
  const BspTree content = build_bsp(grid, 8, VolumeBalance::Content), naive = build_bsp(grid, 8, VolumeBalance::Naive);
  std::printf("[bsp] neghip k=2, 8 leaves: content max/min %.3f, naive %.3f\n", content.imbalance(), naive.imbalance());
  EXPECT_LE(content.imbalance(), 1.15);
  EXPECT_GE(naive.imbalance(), 2.0);
}

TEST(BspPartition, LeavesTileTheVolumeForAnyLeafCount) {
  const SupervoxelGrid grid = neghip_grid(4);
  for (int leaves = 1; leaves <= 13; ++leaves) {
    for (VolumeBalance b : {VolumeBalance::Content, VolumeBalance::Naive}) {
      const BspTree tree = build_bsp(grid, leaves, b);
      ASSERT_EQ(int(tree.leaves.size()), leaves);
      EXPECT_EQ(int(tree.internal_breadth_first().size()), leaves - 1);
      std::uint64_t full = 0, volume = 0;
      for (int l : tree.leaves) {
        const BspNode& n = tree.nodes[std::size_t(l)];
        full += n.full;
        const glm::ivec3 e = n.hi - n.lo;
        volume += std::uint64_t(e.x) * e.y * e.z;
      }
      EXPECT_EQ(full, grid.full_count());
      EXPECT_EQ(volume, grid.size());
      // Each internal node cuts its box along its longest axis (ties: lowest axis).
      for (const BspNode& n : tree.nodes) {
        if (n.axis < 0) continue;
        const glm::ivec3 e = n.hi - n.lo;
        EXPECT_EQ(e[n.axis], std::max({e.x, e.y, e.z}));
        EXPECT_GT(n.cut, n.lo[n.axis]);
        EXPECT_LT(n.cut, n.hi[n.axis]);
      }
    }
  }
}

TEST(BspPartition, TooManyLeavesForTheGrid) {
  Volume v;
  allocate_volume(v, {5, 5, 5}, "tiny");
  SupervoxelGrid grid(v, 4);  // one supervoxel
  grid.classify([](float, float) { return true; });
  test::expect_input_error([&] { build_bsp(grid, 2, VolumeBalance::Content); }, {"cannot split a single supervoxel"});
}

}  // namespace
}  // namespace pvr
