// Greedy-Cuts against the independent checker: every grid point within epsilon
// of the TIN and the domain covered exactly once (weak feasibility), on the
// shared DEMs and on generated extremes.
#include <gtest/gtest.h>

#include <random>

#include "pvr/tin/greedy_cuts.hpp"
#include "pvr/tin/tin_checker.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

HeightField generated(int w, int h, const std::function<double(int, int)>& f) {
  HeightField d;
  d.allocate(w, h, "generated " + std::to_string(w) + "x" + std::to_string(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      d.heights[d.index(x, y)] = f(x, y);
      d.valid[d.index(x, y)] = 1;
    }
  return d;
}

void expect_weak_tin(const HeightField& dem, double eps) {
  GreedyCutsStats stats;
  const Tin tin = greedy_cuts_tin(dem, {eps, Feasibility::Weak}, &stats);
  const TinCheck c = check_tin(dem, tin);
  EXPECT_TRUE(c.covers_exactly_once()) << dem.description << " eps " << eps << ": " << c.first_problem;
  EXPECT_LE(c.max_error, eps + 1e-9) << dem.description << " eps " << eps;
  EXPECT_EQ(stats.fallbacks, 0u);
  EXPECT_EQ(stats.triangles, tin.triangles.size());
}

TEST(GreedyCuts, WeakOnGeneratedTerrains) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> noise(-5, 5);
  std::vector<HeightField> dems = {
      generated(20, 15, [](int, int) { return 7.0; }),                                     // flat
      generated(21, 21, [](int x, int y) { return x == 10 && y == 10 ? 100.0 : 0.0; }),     // a single spike
      generated(30, 20, [](int x, int) { return 50.0 - 4.0 * std::abs(x - 15); }),          // a ridge
      generated(25, 25, [](int x, int) { return x < 12 ? 0.0 : 30.0; }),                   // a step fault
      generated(24, 18, [&](int, int) { return noise(rng); }),                             // white noise
      generated(2, 2, [](int x, int y) { return double(x * 3 + y); }),                     // 2x2
      generated(2, 40, [](int, int y) { return std::sin(y * 0.7) * 10; }),                  // 2 x N
      generated(40, 2, [](int x, int) { return std::cos(x * 0.5) * 10; }),                  // N x 2
      generated(30, 30, [](int x, int y) { return 1e6 + 0.01 * (x * x + y * y); }),        // huge heights
  };
  for (const HeightField& d : dems) {
    for (double eps : {0.0, 0.5, 3.0, 1000.0}) expect_weak_tin(d, eps);
  }
}

TEST(GreedyCuts, WeakOnSharedDems) {
  for (const char* f : {"terrain/landlab_west_bijou_escarpment_129x67.asc", "terrain/landlab_SRTMGL3_boulder_240x144.asc"}) {
    const HeightField d = read_height_field(test::shared_data(f));
    for (double eps : {1.0, 10.0, 100.0}) expect_weak_tin(d, eps);
  }
}

TEST(GreedyCuts, FlatTerrainNeedsTwoTriangles) {
  const HeightField flat = generated(50, 40, [](int, int) { return 3.0; });
  GreedyCutsStats stats;
  const Tin tin = greedy_cuts_tin(flat, {0.0, Feasibility::Weak}, &stats);
  EXPECT_EQ(tin.triangles.size(), 2u);
}

TEST(GreedyCuts, StrongCoversExactlyOnce) {
  // Strong feasibility still needs the least-deviation fallback on real terrain
  // (counted in the stats); coverage is exact regardless.
  const HeightField d = read_height_field(test::shared_data("terrain/landlab_west_bijou_escarpment_129x67.asc"));
  GreedyCutsStats stats;
  const Tin tin = greedy_cuts_tin(d, {1.0, Feasibility::Strong}, &stats);
  const TinCheck c = check_tin(d, tin);
  EXPECT_TRUE(c.covers_exactly_once()) << c.first_problem;
  const HeightField ridge = generated(30, 20, [](int x, int) { return 50.0 - 4.0 * std::abs(x - 15); });
  const Tin exact = greedy_cuts_tin(ridge, {0.5, Feasibility::Strong}, &stats);
  const TinCheck r = check_tin(ridge, exact);
  EXPECT_TRUE(r.covers_exactly_once());
  EXPECT_LE(r.max_error_continuous, 0.5 + 1e-9);  // a ridge along grid lines needs no fallback
  EXPECT_EQ(stats.fallbacks, 0u);
}

TEST(GreedyCuts, RejectsWhatItDoesNotHandle) {
  HeightField holes = generated(5, 5, [](int, int) { return 0.0; });
  holes.valid[7] = 0;
  test::expect_input_error([&] { greedy_cuts_tin(holes, {1.0, Feasibility::Weak}); }, {"NODATA"});
  const HeightField line = generated(1, 9, [](int, int) { return 0.0; });
  test::expect_input_error([&] { greedy_cuts_tin(line, {1.0, Feasibility::Weak}); }, {"at least 2x2"});
  const HeightField ok = generated(3, 3, [](int, int) { return 0.0; });
  test::expect_input_error([&] { greedy_cuts_tin(ok, {-1.0, Feasibility::Weak}); }, {"epsilon"});
}

}  // namespace
}  // namespace pvr
