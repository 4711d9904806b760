// Greedy-Cuts against the independent checker: every grid point within epsilon
// of the TIN and the valid domain covered exactly once, on the shared DEMs and
// on generated extremes (NODATA islands included), for weak and strong
// feasibility; features kept; working memory that follows the boundary.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <string>

#include "generated_dems.hpp"
#include "pvr/io/procedural_height_field.hpp"
#include "pvr/tin/greedy_cuts.hpp"
#include "pvr/tin/tin_checker.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

using test::generated;
using test::generated_terrains;
using test::with_nodata;

GreedyCutsOptions options(double eps, Feasibility f) {
  GreedyCutsOptions o;
  o.epsilon = eps;
  o.feasibility = f;
  return o;
}

TinCheck expect_valid_tin(const HeightField& dem, const GreedyCutsOptions& o, GreedyCutsStats* out = nullptr) {
  GreedyCutsStats stats;
  const Tin tin = greedy_cuts_tin(dem, o, &stats);
  const TinCheck c = check_tin(dem, tin);
  const std::string what = dem.description + " eps " + std::to_string(o.epsilon) +
                           (o.feasibility == Feasibility::Strong ? " strong" : " weak");
  EXPECT_TRUE(c.covers_exactly_once()) << what << ": " << c.first_problem;
  EXPECT_EQ(stats.triangles, tin.triangles.size()) << what;
  if (o.feasibility == Feasibility::Weak) {
    EXPECT_LE(c.max_error, o.epsilon + 1e-9) << what;
    // Least-deviation ears can only come from the strong pass, and only weakly feasible ones are kept.
    EXPECT_EQ(stats.fallbacks_over_epsilon_at_grid_points, 0u) << what;
    EXPECT_TRUE(stats.made_by_strong_pass || stats.fallbacks == 0) << what << ": fallbacks in the weak pass";
  } else if (o.strict_strong) {
    // Strong holds on the whole surface: no least-deviation ear was kept.
    EXPECT_EQ(stats.fallbacks, 0u) << what;
    EXPECT_LE(c.max_error, o.epsilon + 1e-9) << what;
    EXPECT_LE(c.max_error_continuous, o.epsilon + 1e-9) << what;
  } else {
    // One pass: the least-deviation fallback (section 6.3.3) is the only way past epsilon, and says by how much.
    const double grid_bound = stats.fallbacks_over_epsilon_at_grid_points == 0
                                  ? o.epsilon
                                  : std::max(o.epsilon, stats.worst_fallback_deviation);
    EXPECT_LE(c.max_error, grid_bound + 1e-9) << what;
    EXPECT_LE(c.max_error_continuous, std::max(o.epsilon, stats.worst_fallback_deviation) + 1e-9) << what;
  }
  if (out) *out = stats;
  return c;
}

TEST(GreedyCuts, OnGeneratedTerrains) {
  for (const HeightField& d : generated_terrains())
    for (double eps : {0.0, 0.5, 3.0, 1000.0}) {
      GreedyCutsStats weak, strong;
      expect_valid_tin(d, options(eps, Feasibility::Weak), &weak);
      expect_valid_tin(d, options(eps, Feasibility::Strong), &strong);
      EXPECT_GE(strong.triangles, weak.triangles) << d.description << " eps " << eps;
    }
  // One pass only: the weak greedy pass by itself is valid too.
  for (const HeightField& d : generated_terrains()) {
    GreedyCutsOptions o = options(0.5, Feasibility::Weak);
    o.keep_smaller_strong = false;
    GreedyCutsStats s;
    expect_valid_tin(d, o, &s);
    EXPECT_FALSE(s.made_by_strong_pass);
  }
}

TEST(GreedyCuts, NodataIslandsAreHoles) {
  std::vector<HeightField> dems;
  for (const HeightField& d : generated_terrains())
    if (d.width > 10 && d.height > 10) dems.push_back(with_nodata(d));
  dems.push_back(make_procedural_height_field("gen:islands:160x120:3"));
  for (const HeightField& d : dems)
    for (Feasibility f : {Feasibility::Weak, Feasibility::Strong})
      for (double eps : {0.0, 0.5, 5.0, 1000.0}) {
        const TinCheck c = expect_valid_tin(d, options(eps, f));
        EXPECT_GT(c.points, 0u);
      }
  // The lone valid sample cannot be covered, and is reported as such.
  const HeightField ringed = with_nodata(generated(30, 30, [](int x, int y) { return double(x + y); }));
  const TinCheck c = check_tin(ringed, greedy_cuts_tin(ringed, options(0.5, Feasibility::Weak)));
  EXPECT_GE(c.isolated, 1u);
  EXPECT_TRUE(c.covers_exactly_once()) << c.first_problem;
}

TEST(GreedyCuts, ProfilesAndEmptyDomainsGiveNoTriangle) {
  for (const HeightField& d :
       {generated(1, 9, [](int, int y) { return double(y); }), generated(9, 1, [](int x, int) { return double(x); }),
        generated(1, 1, [](int, int) { return 1.0; })}) {
    GreedyCutsStats stats;
    const Tin tin = greedy_cuts_tin(d, options(1.0, Feasibility::Weak), &stats);
    EXPECT_TRUE(tin.triangles.empty());
    const TinCheck c = check_tin(d, tin);
    EXPECT_TRUE(c.covers_exactly_once()) << c.first_problem;
    EXPECT_EQ(c.isolated, d.valid_count());
  }
  HeightField none = generated(6, 6, [](int, int) { return 0.0; });
  std::fill(none.valid.begin(), none.valid.end(), 0);
  EXPECT_TRUE(greedy_cuts_tin(none, options(1.0, Feasibility::Strong)).triangles.empty());
}

// One test a DEM, so that ctest spreads them over its slots.
class SharedDem : public ::testing::TestWithParam<const char*> {};

TEST_P(SharedDem, GreedyCutsAtEveryEpsilonIsAValidTin) {
  const char* f = GetParam();
  // Under ASan + UBSan this DEM alone took 96 s of the test run's 15 minutes; the
  // smaller three take the same paths there, and the plain build checks it whole.
  if (test::under_sanitizers() && std::string(f) == "terrain/SainteHelens.dem") {
    GTEST_SKIP() << "checked by the unsanitized copy of this test";
  }
  const HeightField d = read_height_field(test::shared_data(f));
  for (double eps : {0.0, 1.0, 10.0, 100.0}) {
    GreedyCutsStats weak, strong;
    expect_valid_tin(d, options(eps, Feasibility::Weak), &weak);
    const TinCheck c = expect_valid_tin(d, options(eps, Feasibility::Strong), &strong);
    EXPECT_GE(strong.triangles, weak.triangles) << f << " eps " << eps;  // strong is the stricter bound
    if (eps == 0.0) {
      // Exactly the DEM's surface: the safe-edge look-ahead leaves no dead end.
      EXPECT_EQ(strong.fallbacks, 0u) << f;
      EXPECT_LE(c.max_error_continuous, 1e-9) << f;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(GreedyCuts, SharedDem,
                         ::testing::Values("terrain/landlab_west_bijou_escarpment_129x67.asc",
                                           "terrain/landlab_SRTMGL3_boulder_240x144.asc",
                                           "terrain/landlab_pre_runout_DEM_80x122.asc", "terrain/SainteHelens.dem"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string name = std::filesystem::path(info.param).stem().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(GreedyCuts, OnePassStrongReportsItsFallbacks) {
  const HeightField d = read_height_field(test::shared_data("terrain/SainteHelens.dem"));
  GreedyCutsOptions o = options(5.0, Feasibility::Strong);
  o.strict_strong = false;
  GreedyCutsStats one;
  expect_valid_tin(d, o, &one);
  GreedyCutsStats strict;
  expect_valid_tin(d, options(5.0, Feasibility::Strong), &strict);
  EXPECT_EQ(strict.fallbacks, 0u);
  EXPECT_GE(strict.strong_passes, 2u);
  // The dissertation's single pass needs least-deviation ears here, and they go past epsilon.
  EXPECT_GT(one.fallbacks, 0u);
  EXPECT_GT(one.worst_fallback_deviation, 5.0);
}

TEST(GreedyCuts, FlatTerrainNeedsTwoTriangles) {
  const HeightField flat = generated(50, 40, [](int, int) { return 3.0; });
  EXPECT_EQ(greedy_cuts_tin(flat, options(0.0, Feasibility::Weak)).triangles.size(), 2u);
  EXPECT_EQ(greedy_cuts_tin(flat, options(0.0, Feasibility::Strong)).triangles.size(), 2u);
}

TEST(GreedyCuts, StrongHoldsOnTheSurfaceWithoutFallback) {
  // Terrains whose creases follow the grid: strong feasibility needs no fallback
  // and holds at every grid-edge crossing.
  for (const HeightField& d : {generated(30, 20, [](int x, int) { return 50.0 - 4.0 * std::abs(x - 15); }),
                               generated(25, 25, [](int x, int) { return x < 12 ? 0.0 : 30.0; }),
                               generated(30, 30, [](int x, int y) { return 3.0 * x - 2.0 * y; })}) {
    for (double eps : {0.0, 0.5, 5.0}) {
      GreedyCutsStats stats;
      const TinCheck c = expect_valid_tin(d, options(eps, Feasibility::Strong), &stats);
      EXPECT_EQ(stats.fallbacks, 0u) << d.description << " eps " << eps;
      EXPECT_LE(c.max_error_continuous, eps + 1e-9) << d.description;
    }
  }
}

TEST(GreedyCuts, PointAndEdgeFeaturesAreKept) {
  const HeightField d = make_procedural_height_field("gen:fractal:120x90:4");
  GreedyCutsOptions o = options(40.0, Feasibility::Weak);
  o.features.points = {{17, 23}, {60, 45}, {0, 50}, {119, 89}};
  o.features.edges = {{{5, 5}, {100, 80}}, {{100, 80}, {110, 10}}, {{10, 85}, {90, 85}}, {{0, 20}, {0, 60}}};
  for (Feasibility f : {Feasibility::Weak, Feasibility::Strong}) {
    o.feasibility = f;
    GreedyCutsStats plain_stats;
    greedy_cuts_tin(d, options(40.0, f), &plain_stats);
    GreedyCutsStats stats;
    const Tin tin = greedy_cuts_tin(d, o, &stats);
    const TinCheck c = check_tin(d, tin);
    EXPECT_TRUE(c.covers_exactly_once()) << c.first_problem;
    EXPECT_LE(c.max_error, 40.0 + 1e-9);  // weak by construction; strong is stricter still
    const FeatureCheck fc = check_tin_features(tin, o.features);
    EXPECT_TRUE(fc.ok()) << fc.first_problem;
    EXPECT_GE(stats.triangles, plain_stats.triangles / 2);  // features cost triangles, not a different algorithm
  }
  // With NODATA holes too: the cut columns avoid crossing the features between grid points.
  const HeightField islands = make_procedural_height_field("gen:islands:120x90:4");
  GreedyCutsOptions io = options(20.0, Feasibility::Weak);
  for (int y = 0; y < islands.height && io.features.points.size() < 3; ++y)
    for (int x = 0; x < islands.width && io.features.points.size() < 3; x += 17)
      if (islands.is_valid(x, y)) io.features.points.push_back({x, y});
  const Tin tin = greedy_cuts_tin(islands, io);
  EXPECT_TRUE(check_tin(islands, tin).covers_exactly_once());
  EXPECT_TRUE(check_tin_features(tin, io.features).ok());
}

TEST(GreedyCuts, FeaturesAreChecked) {
  const HeightField d = generated(20, 20, [](int x, int y) { return double(x * y); });
  GreedyCutsOptions o = options(1.0, Feasibility::Weak);
  o.features.points = {{25, 3}};
  test::expect_input_error([&] { greedy_cuts_tin(d, o); }, {"outside", "(25, 3)"});
  o.features.points.clear();
  o.features.edges = {{{0, 0}, {10, 9}}, {{0, 9}, {10, 0}}};
  test::expect_input_error([&] { greedy_cuts_tin(d, o); }, {"cross between grid points"});
  HeightField holes = d;
  holes.valid[holes.index(5, 5)] = 0;
  o.features.edges = {{{0, 0}, {10, 10}}};
  test::expect_input_error([&] { greedy_cuts_tin(holes, o); }, {"crosses NODATA"});
  o.features.edges.clear();
  o.features.points = {{5, 5}};
  test::expect_input_error([&] { greedy_cuts_tin(holes, o); }, {"NODATA"});
}

TEST(GreedyCuts, WorkingMemoryFollowsTheBoundary) {
  // A large terrain: the polygons held at the peak are fewer vertices than the
  // domain's perimeter, a small fraction of the triangles, and a tenth of the heights' bytes.
  const HeightField d = make_procedural_height_field("gen:fractal:1200x1200:2");
  const GreedyCutsStats s = greedy_cuts(d, options(2.0, Feasibility::Weak), [](glm::ivec2, glm::ivec2, glm::ivec2) {});
  EXPECT_GT(s.triangles, 100000u);
  EXPECT_LT(s.peak_polygon_vertices, std::size_t(2 * (d.width + d.height)));
  EXPECT_LT(s.peak_polygon_vertices * 50, s.triangles);
  EXPECT_LT(s.peak_polygon_bytes, d.heights.size() * sizeof(double) / 10);
}

TEST(GreedyCuts, RejectsBadEpsilon) {
  const HeightField ok = generated(3, 3, [](int, int) { return 0.0; });
  test::expect_input_error([&] { greedy_cuts_tin(ok, options(-1.0, Feasibility::Weak)); }, {"epsilon"});
  test::expect_input_error([&] { greedy_cuts_tin(ok, options(std::nan(""), Feasibility::Weak)); }, {"epsilon"});
}

}  // namespace
}  // namespace pvr
