// The brute-force TIN checker finds every kind of defect it claims to.
#include <gtest/gtest.h>

#include "pvr/tin/tin_checker.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

HeightField grid(int w, int h, double (*f)(int, int)) {
  HeightField d;
  d.allocate(w, h, "test");
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      d.heights[d.index(x, y)] = f(x, y);
      d.valid[d.index(x, y)] = 1;
    }
  return d;
}

// The two triangles of the whole rectangle, counter-clockwise in (column, row).
Tin two_triangles(int w, int h) {
  Tin t;
  t.vertices = {{0, 0}, {w - 1, 0}, {w - 1, h - 1}, {0, h - 1}};
  t.triangles = {{0, 1, 2}, {0, 2, 3}};
  return t;
}

TEST(TinChecker, ExactFitOfAPlane) {
  const HeightField plane = grid(9, 7, [](int x, int y) { return 2.0 * x - 0.5 * y + 3; });
  const TinCheck c = check_tin(plane, two_triangles(9, 7));
  EXPECT_TRUE(c.covers_exactly_once()) << c.first_problem;
  EXPECT_EQ(c.points, 63u);
  EXPECT_NEAR(c.max_error, 0, 1e-12);
  EXPECT_NEAR(c.max_error_continuous, 0, 1e-12);
  EXPECT_GT(c.min_angle_degrees, 30);
}

TEST(TinChecker, ErrorOfASpike) {
  const HeightField spike = grid(5, 5, [](int x, int y) { return x == 2 && y == 2 ? 10.0 : 0.0; });
  const TinCheck c = check_tin(spike, two_triangles(5, 5));
  EXPECT_TRUE(c.covers_exactly_once());
  EXPECT_DOUBLE_EQ(c.max_error, 10);
  EXPECT_NEAR(c.rms_error, 10 / 5.0, 1e-12);  // one point in 25
}

TEST(TinChecker, StrongErrorSeesGridEdgeCrossings) {
  // Raised (1,0) and (0,1); the TIN triangle (0,0),(1,0),(0,1) has no grid
  // point inside (weakly exact), but its edge (1,0)-(0,1), at height 4, crosses
  // the DEM's diagonal (0,0)-(1,1), at height 0 there: strong error 4 at (0.5, 0.5).
  HeightField d = grid(3, 3, [](int, int) { return 0.0; });
  d.heights[d.index(1, 0)] = d.heights[d.index(0, 1)] = 4.0;
  Tin t;
  t.vertices = {{0, 0}, {1, 0}, {0, 1}};
  t.triangles = {{0, 1, 2}};
  TinCheck c = check_tin(d, t);
  EXPECT_DOUBLE_EQ(c.max_error, 0.0);
  EXPECT_NEAR(c.max_error_continuous, 4.0, 1e-12);
  // The triangle on the other side of the DEM's own diagonal agrees everywhere.
  HeightField e = grid(3, 3, [](int x, int y) { return double(x + y); });
  Tin u;
  u.vertices = {{0, 0}, {1, 0}, {1, 1}};
  u.triangles = {{0, 1, 2}};
  c = check_tin(e, u);
  EXPECT_NEAR(c.max_error_continuous, 0.0, 1e-12);
  // A flat triangle whose hypotenuse crosses a raised cell diagonal.
  HeightField f = grid(3, 3, [](int, int) { return 0.0; });
  f.heights[f.index(2, 2)] = 8.0;
  Tin w;
  w.vertices = {{1, 1}, {2, 1}, {1, 2}};
  w.triangles = {{0, 1, 2}};
  c = check_tin(f, w);
  EXPECT_DOUBLE_EQ(c.max_error, 0.0);
  EXPECT_NEAR(c.max_error_continuous, 4.0, 1e-9);  // at (1.5, 1.5) the DEM's diagonal is at 4
}

TEST(TinChecker, FindsGapsOverlapsTJunctionsAndBadTriangles) {
  const HeightField flat = grid(5, 5, [](int, int) { return 1.0; });
  Tin gap = two_triangles(5, 5);
  gap.triangles.pop_back();
  TinCheck c = check_tin(flat, gap);
  EXPECT_GT(c.uncovered, 0u);
  EXPECT_FALSE(c.covers_exactly_once());

  Tin overlap = two_triangles(5, 5);
  overlap.vertices.push_back({2, 2});
  overlap.triangles.push_back({0, 1, 4});  // lies over part of the first triangle
  c = check_tin(flat, overlap);
  EXPECT_GT(c.overlapped, 0u);

  // (2,0) splits the top edge on one side only.
  Tin t;
  t.vertices = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {2, 0}};
  t.triangles = {{0, 4, 2}, {4, 1, 2}, {0, 2, 3}};
  c = check_tin(flat, t);
  EXPECT_TRUE(c.uncovered == 0 && c.overlapped == 0) << c.first_problem;
  EXPECT_EQ(c.t_junctions, 0u);  // (2,0) is a vertex of both triangles that share its edges
  Tin tj;
  tj.vertices = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {2, 2}};
  tj.triangles = {{0, 1, 4}, {4, 1, 2}, {0, 2, 3}};  // (2,2) lies inside edge (0,0)-(4,4) of the last
  c = check_tin(flat, tj);
  EXPECT_GT(c.t_junctions, 0u);

  Tin bad;
  bad.vertices = {{0, 0}, {4, 0}, {4, 4}, {9, 9}};
  bad.triangles = {{0, 2, 1}, {0, 2, 3}, {0, 0, 1}};  // clockwise, out of the grid, degenerate
  c = check_tin(flat, bad);
  EXPECT_EQ(c.degenerate, 3u);
}

TEST(TinChecker, NodataMustStayUncovered) {
  HeightField d = grid(5, 5, [](int, int) { return 0.0; });
  d.valid[d.index(2, 2)] = 0;
  const TinCheck c = check_tin(d, two_triangles(5, 5));
  EXPECT_EQ(c.covered_nodata, 1u);
  EXPECT_EQ(c.points, 24u);
}

TEST(TinChecker, SliversAreCounted) {
  const HeightField flat = grid(101, 3, [](int, int) { return 0.0; });
  Tin t;
  t.vertices = {{0, 0}, {100, 0}, {100, 1}};
  t.triangles = {{0, 1, 2}};
  const TinCheck c = check_tin(flat, t);
  EXPECT_EQ(c.slivers, 1u);
  EXPECT_LT(c.min_angle_degrees, 1.0);
  EXPECT_EQ(c.min_angle_histogram[0], 1u);
}

}  // namespace
}  // namespace pvr
