// PARC supervoxels: bounds include the trilinear overlap, and classification
// is conservative: a sample in a supervoxel that is not full has zero opacity.
#include <gtest/gtest.h>

#include <random>

#include "pvr/core/transfer_table.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/regular/supervoxel_grid.hpp"
#include "pvr/regular/supervoxel_traversal.hpp"
#include "pvr/regular/trilinear.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

// The full supervoxels' coordinates, in x-fastest order.
std::vector<glm::ivec3> full_positions(const SupervoxelGrid& grid) {
  std::vector<glm::ivec3> out;
  for (int z = 0; z < grid.counts().z; ++z)
    for (int y = 0; y < grid.counts().y; ++y)
      for (int x = 0; x < grid.counts().x; ++x)
        if (grid.full({x, y, z})) out.emplace_back(x, y, z);
  return out;
}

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
    if (k <= 4) {
      EXPECT_LT(grid.full_count(), grid.size());
    }
    EXPECT_EQ(full_positions(grid).size(), grid.full_count());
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

TEST(SupervoxelGrid, FullBoxIsTheTightBoxOfTheFullSupervoxels) {
  Volume v = zero_volume({40, 33, 29});
  SupervoxelGrid empty(v, 4);
  empty.classify([](float, float hi) { return hi > 0.5f; });
  EXPECT_EQ(empty.full_count(), 0u);
  EXPECT_GT(empty.full_box_lo().x, empty.full_box_hi().x);
  int runs = 0;
  for_each_full_interval(empty, {-5, 3, 4}, glm::normalize(glm::dvec3(1, 0.2, 0.1)), 5, 60,
                         [&](double, double) { return ++runs, true; });
  EXPECT_EQ(runs, 0);

  v.values[v.index(8, 30, 6)] = 1;    // supervoxels 1..2 along x (on their shared face), 7 along y, 1 along z
  v.values[v.index(21, 13, 27)] = 1;  // 5, 3, 6
  v.update_range();
  SupervoxelGrid grid(v, 4);
  grid.classify([](float, float hi) { return hi > 0.5f; });
  glm::ivec3 lo = grid.counts(), hi(-1);
  for (const glm::ivec3& c : full_positions(grid)) lo = glm::min(lo, c), hi = glm::max(hi, c);
  EXPECT_EQ(grid.full_box_lo(), lo);
  EXPECT_EQ(grid.full_box_hi(), hi);
  EXPECT_EQ(lo, glm::ivec3(1, 3, 1));
  EXPECT_EQ(hi, glm::ivec3(5, 7, 6));
}

// Dilated by r (what a beam's axis walks, ray_beams.hpp): grown by r on every
// side, a supervoxel full exactly when a full one lies within r on every axis.
TEST(SupervoxelGrid, DilatedIsFullWhereAFullOneIsWithinR) {
  std::mt19937 rng(5);
  Volume v = zero_volume({37, 30, 26});
  for (int n = 0; n < 12; ++n) v.values[std::uniform_int_distribution<std::size_t>(0, v.voxel_count() - 1)(rng)] = 1;
  v.update_range();
  SupervoxelGrid grid(v, 4);
  grid.classify([](float, float hi) { return hi > 0.5f; });
  ASSERT_GT(grid.full_count(), 0u);
  for (int r : {0, 1, 2}) {
    const SupervoxelGrid g = grid.dilated(r);
    ASSERT_EQ(g.counts(), grid.counts() + 2 * r);
    std::size_t full = 0;
    glm::ivec3 lo = g.counts(), hi(-1);
    for (int z = 0; z < g.counts().z; ++z)
      for (int y = 0; y < g.counts().y; ++y)
        for (int x = 0; x < g.counts().x; ++x) {
          bool want = false;
          for (const glm::ivec3& c : full_positions(grid))
            want |= glm::all(glm::lessThanEqual(glm::abs(c + r - glm::ivec3(x, y, z)), glm::ivec3(r)));
          ASSERT_EQ(g.full({x, y, z}), want) << "r " << r << " at " << x << " " << y << " " << z;
          if (want) ++full, lo = glm::min(lo, glm::ivec3(x, y, z)), hi = glm::max(hi, glm::ivec3(x, y, z));
        }
    EXPECT_EQ(g.full_count(), full);
    EXPECT_EQ(g.full_box_lo(), lo);
    EXPECT_EQ(g.full_box_hi(), hi);
    for (int z = 0; z < g.macro_counts().z; ++z)  // a block is full when one of its supervoxels is
      for (int y = 0; y < g.macro_counts().y; ++y)
        for (int x = 0; x < g.macro_counts().x; ++x) {
          const glm::ivec3 b(x, y, z), first = b * SupervoxelGrid::kMacro;
          const bool any = g.full_count_in(first, first + SupervoxelGrid::kMacro) > 0;
          EXPECT_EQ(g.macro_full_flags()[(std::size_t(z) * g.macro_counts().y + y) * g.macro_counts().x + x] != 0, any);
        }
  }
  test::expect_input_error([&] { (void)grid.dilated(-1); }, {"r >= 0"});
}

TEST(SupervoxelGrid, RejectsSizeZero) {
  test::expect_input_error([] { SupervoxelGrid(zero_volume({4, 4, 4}), 0); }, {"supervoxel size"});
}

// The walk's runs are exactly the parts of a ray inside full supervoxels,
// through both of its levels: blocks of kMacro^3 supervoxels, crossed in one
// step when empty, and the supervoxels of the others. Rays along the axes and
// the diagonals (ties between planes) included.
TEST(SupervoxelWalk, RunsAreThePartsOfTheRayInFullSupervoxels) {
  std::mt19937 rng(11);
  const glm::ivec3 dims(75, 61, 53);
  for (int k : {1, 2, 3}) {
    Volume v = zero_volume(dims);
    // A few boxes of nonzero voxels: most blocks stay empty, some are partly full.
    for (int box = 0; box < 5; ++box) {
      const glm::ivec3 lo(rng() % 70, rng() % 56, rng() % 48), size(1 + rng() % 5, 1 + rng() % 5, 1 + rng() % 5);
      for (int z = lo.z; z < std::min(lo.z + size.z, dims.z); ++z)
        for (int y = lo.y; y < std::min(lo.y + size.y, dims.y); ++y)
          for (int x = lo.x; x < std::min(lo.x + size.x, dims.x); ++x) v.values[v.index(x, y, z)] = 1;
    }
    v.update_range();
    SupervoxelGrid grid(v, k);
    grid.classify([](float, float hi) { return hi > 0.5f; });
    ASSERT_GT(grid.full_count(), 0u);
    std::size_t empty_blocks = 0;
    const glm::ivec3 mc = grid.macro_counts();
    for (int i = 0; i < mc.x * mc.y * mc.z; ++i) empty_blocks += grid.macro_full_flags()[i] == 0;
    EXPECT_GT(empty_blocks, 0u) << "k " << k;

    const glm::dvec3 hi = glm::dvec3(dims - 1);
    std::normal_distribution<double> gauss;
    std::uniform_real_distribution<double> unit(0, 1);
    std::vector<glm::dvec3> directions = {{1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {1, 1, 1}, {-1, 1, 0}, {1, -1, -1}};
    for (int i = 0; i < 200; ++i) directions.push_back({gauss(rng), gauss(rng), gauss(rng)});
    const std::vector<glm::ivec3> full = full_positions(grid);
    int rays = 0;
    for (const glm::dvec3& dir : directions) {
      const glm::dvec3 d = glm::normalize(dir);
      // Through a random point of the box or of a full supervoxel, from well outside the box.
      const glm::dvec3 anywhere(unit(rng) * hi.x, unit(rng) * hi.y, unit(rng) * hi.z);
      const glm::dvec3 in_full = glm::min(glm::dvec3(full[rng() % full.size()] * k) + unit(rng) * k, hi);
      const glm::dvec3 through = (rng() % 2) ? anywhere : in_full;
      const glm::dvec3 o = through - d * 200.0;
      double t0 = 0, t1 = 1e300;
      for (int a = 0; a < 3; ++a) {
        if (d[a] == 0) continue;
        double ta = (0 - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta), t1 = std::min(t1, tb);
      }
      ASSERT_LT(t0, t1);
      std::vector<std::pair<double, double>> runs;
      for_each_full_interval(grid, o, d, t0, t1, [&](double a, double b) {
        runs.push_back({a, b});
        return true;
      });
      for (std::size_t r = 0; r < runs.size(); ++r) {
        EXPECT_LE(runs[r].first, runs[r].second);
        if (r > 0) {
          EXPECT_LE(runs[r - 1].second, runs[r].first);
        }
      }
      for (int i = 0; i < 3000; ++i) {
        const double t = t0 + (t1 - t0) * (i + 0.5) / 3000;
        const glm::dvec3 p = (o + d * t) / double(k);
        bool on_plane = false;  // a point on a supervoxel face belongs to either side
        for (int a = 0; a < 3; ++a) on_plane |= std::abs(p[a] - std::round(p[a])) < 1e-7;
        const auto near_end = [&](double e) { return std::abs(t - e) < 1e-7; };
        if (on_plane ||
            std::any_of(runs.begin(), runs.end(), [&](auto& r) { return near_end(r.first) || near_end(r.second); }))
          continue;
        const glm::ivec3 c = glm::clamp(glm::ivec3(glm::floor(p)), glm::ivec3(0), grid.counts() - 1);
        const bool inside = std::any_of(runs.begin(), runs.end(), [&](auto& r) { return t > r.first && t < r.second; });
        ASSERT_EQ(inside, grid.full(c)) << "k " << k << " direction " << d.x << " " << d.y << " " << d.z << " t " << t;
      }
      rays += !runs.empty();
      // Stopping at the first run reports that run only.
      int reported = 0;
      for_each_full_interval(grid, o, d, t0, t1, [&](double, double) { return ++reported, false; });
      EXPECT_EQ(reported, runs.empty() ? 0 : 1);
    }
    EXPECT_GT(rays, 50) << "k " << k;
  }
}

}  // namespace
}  // namespace pvr
