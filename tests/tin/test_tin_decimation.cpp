// Decimation (issue 16) against the independent checker: every TIN it makes
// holds epsilon at every valid grid point (weak) or on the whole surface
// (strong), covers the valid domain exactly once with NODATA holes left open,
// keeps the features, and never has more triangles than the TIN it started
// from; on the shared DEMs, generated extremes, 2xN, Nx2 and epsilon 0.
#include <gtest/gtest.h>

#include "../../src/tin/grid_predicates.hpp"
#include "../../src/tin/polygon_triangulation.hpp"
#include "generated_dems.hpp"
#include "pvr/io/procedural_height_field.hpp"
#include "pvr/tin/greedy_insertion.hpp"
#include "pvr/tin/tin_checker.hpp"
#include "pvr/tin/tin_decimation.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

Tin insertion_tin(const HeightField& dem, double eps) {
  Tin tin;
  greedy_insertion(dem, eps, [&](glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) { append_triangle(tin, a, b, c); });
  return tin;
}

Tin greedy_cuts_start(const HeightField& dem, double eps, Feasibility f, const TinFeatures& features = {}) {
  GreedyCutsOptions o;
  o.epsilon = eps;
  o.feasibility = f;
  o.features = features;
  o.keep_smaller_strong = false;
  return greedy_cuts_tin(dem, o);
}

// Decimates `start`, checks the result and returns it.
Tin expect_valid_decimation(const HeightField& dem, const Tin& start, double eps, Feasibility f,
                            const std::string& what, const TinFeatures& features = {}) {
  TinDecimationOptions o;
  o.epsilon = eps;
  o.feasibility = f;
  o.features = features;
  TinDecimationStats stats;
  const Tin tin = decimate_tin(dem, start, o, &stats);
  const std::string where = what + " (" + dem.description + ", eps " + std::to_string(eps) +
                            (f == Feasibility::Strong ? ", strong)" : ", weak)");
  const TinCheck c = check_tin(dem, tin), before = check_tin(dem, start);
  EXPECT_TRUE(c.covers_exactly_once()) << where << ": " << c.first_problem;
  EXPECT_EQ(c.isolated, before.isolated) << where;
  EXPECT_LE(c.max_error, eps + 1e-9 * std::max(1.0, eps)) << where;
  if (f == Feasibility::Strong) {
    // Edge features are kept as they are, and may stray more on the surface (Greedy-Cuts' own test bounds them weakly).
    EXPECT_LE(c.max_error_continuous, std::max(eps, before.max_error_continuous) + 1e-6) << where;
    if (features.edges.empty()) {
      EXPECT_LE(c.max_error_continuous, eps + 1e-6) << where;
    }
  }
  EXPECT_LE(tin.triangles.size(), start.triangles.size()) << where;
  EXPECT_EQ(stats.triangles, tin.triangles.size()) << where;
  EXPECT_EQ(stats.triangles_before, start.triangles.size()) << where;
  if (!features.empty()) {
    const FeatureCheck fc = check_tin_features(tin, features);
    EXPECT_TRUE(fc.ok()) << where << ": " << fc.first_problem;
  }
  return tin;
}

TEST(TinDecimation, OnGeneratedTerrains) {
  for (const HeightField& d : test::generated_terrains())
    for (double eps : {0.0, 0.5, 3.0, 1000.0}) {
      expect_valid_decimation(d, insertion_tin(d, eps), eps, Feasibility::Weak, "from insertion");
      for (Feasibility f : {Feasibility::Weak, Feasibility::Strong})
        expect_valid_decimation(d, greedy_cuts_start(d, eps, f), eps, f, "from greedy-cuts");
    }
}

TEST(TinDecimation, FromTheFullGridDownToTwoTrianglesWhenFlat) {
  // The DEM's own triangulation (every grid point a vertex) is the extreme start.
  for (const HeightField& d : {test::generated(30, 20, [](int, int) { return 7.0; }),
                               test::generated(25, 17, [](int x, int y) { return 3.0 * x - 2.0 * y + 1e6; })}) {
    Tin grid;
    for (int y = 0; y + 1 < d.height; ++y)
      for (int x = 0; x + 1 < d.width; ++x) {
        append_triangle(grid, {x, y}, {x + 1, y}, {x + 1, y + 1});
        append_triangle(grid, {x, y}, {x + 1, y + 1}, {x, y + 1});
      }
    for (Feasibility f : {Feasibility::Weak, Feasibility::Strong}) {
      const Tin tin = expect_valid_decimation(d, grid, 0.0, f, "from the grid");
      EXPECT_EQ(tin.triangles.size(), 2u) << d.description;  // a plane: only the corners stay
    }
  }
}

TEST(TinDecimation, NodataHolesAndPinchesStay) {
  std::vector<HeightField> dems;
  for (const HeightField& d : test::generated_terrains())
    if (d.width > 10 && d.height > 10) dems.push_back(test::with_nodata(d));
  dems.push_back(make_procedural_height_field("gen:islands:160x120:3"));
  for (const HeightField& d : dems)
    for (double eps : {0.0, 0.5, 5.0, 1000.0}) {
      expect_valid_decimation(d, insertion_tin(d, eps), eps, Feasibility::Weak, "from insertion");
      expect_valid_decimation(d, greedy_cuts_start(d, eps, Feasibility::Strong), eps, Feasibility::Strong,
                              "from greedy-cuts");
    }
}

TEST(TinDecimation, OnSharedDemsFewerTrianglesThanItsStart) {
  for (const char* f :
       {"terrain/landlab_west_bijou_escarpment_129x67.asc", "terrain/landlab_SRTMGL3_boulder_240x144.asc",
        "terrain/landlab_pre_runout_DEM_80x122.asc", "terrain/SainteHelens.dem"}) {
    const HeightField d = read_height_field(test::shared_data(f));
    for (double eps : {1.0, 10.0}) {
      const Tin start = insertion_tin(d, eps);
      const Tin weak = expect_valid_decimation(d, start, eps, Feasibility::Weak, f);
      EXPECT_LT(weak.triangles.size(), start.triangles.size()) << f << " eps " << eps;
    }
    // Strong on a window: the whole St Helens takes seconds.
    const HeightField w = crop_height_field(d, 0, 0, std::min(d.width, 120), std::min(d.height, 67));
    const Tin start = greedy_cuts_start(w, 5.0, Feasibility::Strong);
    const Tin strong = expect_valid_decimation(w, start, 5.0, Feasibility::Strong, f);
    if (start.triangles.size() > 2) {
      EXPECT_LT(strong.triangles.size(), start.triangles.size()) << f;
    }
  }
}

TEST(TinDecimation, PointAndEdgeFeaturesAreKept) {
  const HeightField d = make_procedural_height_field("gen:fractal:120x90:4");
  TinFeatures features;
  features.points = {{17, 23}, {60, 45}, {0, 50}, {119, 89}};
  features.edges = {{{5, 5}, {100, 80}}, {{100, 80}, {110, 10}}, {{10, 85}, {90, 85}}, {{0, 20}, {0, 60}}};
  for (Feasibility f : {Feasibility::Weak, Feasibility::Strong})
    for (double eps : {5.0, 40.0})
      expect_valid_decimation(d, greedy_cuts_start(d, eps, f, features), eps, f, "features", features);
}

TEST(TinDecimation, AZeroBudgetHandsBackItsStart) {
  const HeightField d = make_procedural_height_field("gen:fractal:100x100:2");
  const Tin start = insertion_tin(d, 2.0);
  TinDecimationOptions o;
  o.epsilon = 2.0;
  o.seconds_budget = 0;
  TinDecimationStats stats;
  const Tin tin = decimate_tin(d, start, o, &stats);
  EXPECT_TRUE(stats.stopped_by_budget);
  EXPECT_EQ(tin.triangles.size(), start.triangles.size());
  EXPECT_TRUE(check_tin(d, tin).covers_exactly_once());
  o.epsilon = -1;
  EXPECT_THROW(decimate_tin(d, start, o), InputError);
}

// The hole-filling triangulation by itself: a non-convex polygon with
// collinear corners gets n - 2 counter-clockwise triangles tiling it, with no
// diagonal outside it; the worst triangle is the best possible.
TEST(TinDecimation, PolygonTriangulationStaysInsideAndMinimisesTheWorst) {
  using tin_detail::P;
  const std::vector<P> polygon = {{0, 0}, {4, 0}, {8, 0}, {8, 6}, {4, 2}, {0, 6}};  // a notch, and 3 collinear corners
  std::int64_t twice_area = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const P a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    twice_area += std::int64_t(a.x) * b.y - std::int64_t(b.x) * a.y;
  }
  int asked = 0;
  const auto area_cost = [&](int i, int j, int k) {
    ++asked;
    return double(tin_detail::cross(polygon[i], polygon[j], polygon[k]));
  };
  const auto r = tin_detail::triangulate_min_max(polygon, area_cost, 1e9);
  ASSERT_TRUE(r.found());
  ASSERT_EQ(r.triangles.size(), polygon.size() - 2);
  std::int64_t sum = 0;
  double worst = 0;
  for (const auto& t : r.triangles) {
    const auto a = tin_detail::cross(polygon[t[0]], polygon[t[1]], polygon[t[2]]);
    EXPECT_GT(a, 0);
    sum += a;
    worst = std::max(worst, double(a));
  }
  EXPECT_EQ(sum, twice_area);
  EXPECT_EQ(worst, r.worst);
  EXPECT_EQ(r.worst, 24.0);  // the best of the four triangulations the notch allows (enumerated by hand)
  EXPECT_GT(asked, 0);
  // A limit below every triangulation's worst: none.
  EXPECT_FALSE(tin_detail::triangulate_min_max(polygon, area_cost, 10.0).found());
  // Too many corners: left alone.
  std::vector<P> big;
  for (int i = 0; i <= tin_detail::kMaxTriangulatedPolygon; ++i) big.push_back({i, i * i});
  EXPECT_FALSE(tin_detail::triangulate_min_max(big, area_cost, 1e9).found());
}

}  // namespace
}  // namespace pvr
