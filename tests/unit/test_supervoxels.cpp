// PARC supervoxels: bounds include the trilinear overlap, and classification
// is conservative: a sample in a supervoxel that is not full has zero opacity.
#include <gtest/gtest.h>

#include <random>

#include "pvr/core/transfer_table.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/regular/supervoxel_grid.hpp"
#include "pvr/regular/trilinear.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

Volume zero_volume(glm::ivec3 dims) {
  Volume v;
  allocate_volume(v, dims, "test");
  return v;
}

TEST(SupervoxelGrid, CountsCoverTheSampledDomain) {
  EXPECT_EQ(SupervoxelGrid(zero_volume({66, 66, 66}), 4).counts(), glm::ivec3(17));  // ceil(65 / 4)
  EXPECT_EQ(SupervoxelGrid(zero_volume({65, 9, 2}), 8).counts(), glm::ivec3(8, 1, 1));
  EXPECT_EQ(SupervoxelGrid(zero_volume({3, 3, 3}), 16).counts(), glm::ivec3(1));
}

TEST(SupervoxelGrid, BoundsIncludeTheSharedBoundaryVoxels) {
  Volume v = zero_volume({9, 9, 9});
  v.values[v.index(4, 2, 2)] = 100;  // on the face shared by supervoxels x=0 and x=1 (k=4)
  v.update_range();
  const SupervoxelGrid grid(v, 4);
  EXPECT_EQ(grid.max_value({0, 0, 0}), 100);
  EXPECT_EQ(grid.max_value({1, 0, 0}), 100);
  EXPECT_EQ(grid.max_value({0, 1, 0}), 0);
}

TEST(SupervoxelGrid, ClassificationIsConservativeForEverySample) {
  Volume v = zero_volume({21, 17, 13});
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> value(0, 255);
  for (float& x : v.values) x = value(rng) < 252 ? 0.0f : value(rng);  // sparse: ~1% nonzero
  v.update_range();
  const TransferFunction tf = TransferFunction::parse_list("{100 1 1 1 0} {150 1 1 1 0.5} {180 1 1 1 0}");
  const TransferTable table(tf, 0.5, ExponentialModel::Exact);
  for (int k : {2, 4, 8}) {
    SupervoxelGrid grid(v, k);
    grid.classify([&](float lo, float hi) { return table.opacity_nonzero_in(lo, hi); });
    EXPECT_GT(grid.full_count(), 0u);
    if (k <= 4) EXPECT_LT(grid.full_count(), grid.size());
    EXPECT_EQ(grid.full_positions().size(), grid.full_count());
    EXPECT_EQ(grid.full_count_in({0, 0, 0}, grid.counts()), grid.full_count());
    const VolumeSampler<float> sampler(v);
    std::uniform_real_distribution<float> ux(0, 20), uy(0, 16), uz(0, 12);
    for (int i = 0; i < 20000; ++i) {
      const glm::vec3 p(ux(rng), uy(rng), uz(rng));
      const glm::ivec3 c = glm::min(glm::ivec3(p / float(k)), grid.counts() - 1);
      if (grid.full(c)) continue;
      ASSERT_EQ(table.lookup(sampler.sample(p.x, p.y, p.z)).alpha, 0.0f) << "k=" << k;
    }
  }
}

TEST(SupervoxelGrid, NeghipWithTheDissertationWindow) {
  const Volume v = read_volume(test::shared_data("volumes/neghip.slc"));
  const TransferFunction tf = TransferFunction::read_file(std::string(PVR_SOURCE_DIR) + "/data/tf/neghip.tf");
  const TransferTable table(tf, 0.5, ExponentialModel::Exact);
  SupervoxelGrid grid(v, 4);
  grid.classify([&](float lo, float hi) { return table.opacity_nonzero_in(lo, hi); });
  // Empty shell and background: well under all supervoxels are full.
  EXPECT_GT(grid.full_count(), grid.size() / 5);
  EXPECT_LT(grid.full_count(), grid.size() / 2);
}

TEST(SupervoxelGrid, RejectsSizeZero) {
  test::expect_input_error([] { SupervoxelGrid(zero_volume({4, 4, 4}), 0); }, {"supervoxel size"});
}

}  // namespace
}  // namespace pvr
