// SegmentIntegrator's batches (the midpoint's AVX2 lanes, the others one by
// one) against the integrator taking one stretch at a time: every transfer
// function shape the lanes treat differently (up to four pieces, more, too many
// points for lanes, transparent runs, steps, one point), and the stretches
// that take other branches (outside the range, at control points, no length,
// depths either side of 1/4, huge depths, NaN where the integrator takes it).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "pvr/irregular/integration/segment_integration.hpp"

namespace pvr {
namespace {

struct Shape {
  std::string name;
  std::vector<ControlPoint> points;
};

std::vector<Shape> shapes() {
  std::vector<ControlPoint> many;
  for (int i = 0; i < 20; ++i) many.push_back({i / 19.0, {i / 19.0, 1 - i / 19.0, 0.5}, (i % 3) / 2.0 * 0.9});
  std::vector<ControlPoint> nine;
  for (int i = 0; i < 9; ++i) nine.push_back({i / 8.0, {0.1 * i, 0.2, 1 - 0.1 * i}, 0.1 * i});
  return {
      // The benchmarks' translucent ramp: four pieces, the last point repeated.
      {"ramp",
       {{0, {0.1, 0.2, 0.9}, 0},
        {0.1, {0.2, 0.7, 1}, 0.08},
        {0.25, {0.9, 0.9, 0.3}, 0.3},
        {1, {1, 0.2, 0.1}, 0.6},
        {1, {1, 0.2, 0.1}, 0.6}}},
      {"two points", {{0.2, {1, 0, 0}, 0.1}, {0.8, {0, 0, 1}, 0.9}}},
      // A step (two points at one scalar) inside, and a transparent run at the start.
      {"step",
       {{0, {1, 1, 1}, 0}, {0.3, {1, 1, 1}, 0}, {0.5, {1, 0, 0}, 0.2}, {0.5, {0, 1, 0}, 0.7}, {1, {0, 0, 1}, 1}}},
      {"nine points", nine},
      {"twenty points", many},
      {"one point", {{0.5, {0.3, 0.6, 0.9}, 0.4}}},
      {"opaque", {{0, {1, 1, 0}, 1}, {1, {0, 1, 1}, 1}}},
  };
}

// Scalars in and beyond [0, 1], control points themselves, lengths across every branch.
std::vector<std::array<double, 3>> stretches(const std::vector<ControlPoint>& points, bool with_nan) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> scalar(-0.2, 1.2), unit(0, 1);
  std::vector<double> lengths = {0.0, 1e-300, 1e-12, 1e-4, 0.01, 0.1, 0.3, 1.0, 3.0, 50.0, 1e6, INFINITY};
  std::vector<std::array<double, 3>> out;
  for (int i = 0; i < 600; ++i) {
    double s0 = scalar(random), s1 = unit(random) < 0.3 ? s0 : scalar(random);
    if (i % 7 == 0) s0 = points[std::size_t(i) % points.size()].scalar;
    if (i % 11 == 0) s1 = points[std::size_t(i / 11) % points.size()].scalar;
    out.push_back({s0, s1, lengths[std::size_t(i) % lengths.size()] * (0.5 + unit(random))});
  }
  if (!with_nan) return out;  // the pre-integration table's lookup takes finite scalars only
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.push_back({nan, 0.5, 0.1});
  out.push_back({0.5, nan, 0.1});
  out.push_back({0.5, 0.5, nan});
  out.push_back({-INFINITY, INFINITY, 0.1});
  return out;
}

TEST(StretchBatches, EveryModeGivesWhatOneStretchAtATimeGives) {
  for (const Shape& shape : shapes()) {
    const TransferFunction tf(shape.points, shape.name);
    for (const SegmentIntegration mode :
         {SegmentIntegration::Exact, SegmentIntegration::Midpoint, SegmentIntegration::Preintegrated}) {
      const SegmentIntegrator integrate(tf, 0.1, mode, 0.1);
      const auto all = stretches(shape.points, mode != SegmentIntegration::Preintegrated);
      std::size_t at = 0;
      // Every batch size, in turn, over the list.
      for (int size = 1; at < all.size(); size = size % StretchBatch::kSize + 1) {
        StretchBatch batch;
        for (; batch.size < size && at < all.size(); ++batch.size, ++at)
          batch.s_front[batch.size] = all[at][0], batch.s_back[batch.size] = all[at][1],
          batch.length[batch.size] = all[at][2];
        StretchColours colours;
        integrate(batch, colours);
        for (int k = 0; k < batch.size; ++k) {
          const Rgba one = integrate(batch.s_front[k], batch.s_back[k], batch.length[k]);
          const std::string where = shape.name + " " + kSegmentIntegrationNames.name(mode) + ": " +
                                    std::to_string(batch.s_front[k]) + " " + std::to_string(batch.s_back[k]) + " " +
                                    std::to_string(batch.length[k]);
          const double got[] = {colours.r[k], colours.g[k], colours.b[k], colours.a[k]};
          const double want[] = {one.r, one.g, one.b, one.a};
          for (int c = 0; c < 4; ++c) {
            if (std::isnan(want[c])) {
              EXPECT_TRUE(std::isnan(got[c])) << where;
              continue;
            }
            // Rounding only: the lanes fuse other multiply-adds than the compiler does.
            EXPECT_NEAR(got[c], want[c], 4e-16 * std::max(1.0, std::abs(want[c]))) << where << " component " << c;
          }
          EXPECT_TRUE(std::isnan(colours.a[k]) || (colours.a[k] >= 0.0 && colours.a[k] <= 1.0)) << where;
        }
      }
    }
  }
}

}  // namespace
}  // namespace pvr
