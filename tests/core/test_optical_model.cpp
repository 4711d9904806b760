// Section 2.3: the over operator, opacity correction, and the closed forms.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include <random>

#include "pvr/core/optical_model.hpp"

namespace pvr {
namespace {

using Rgba = PremultipliedRgba<double>;

Rgba random_premultiplied(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double a = u(rng);
  return {u(rng) * a, u(rng) * a, u(rng) * a, a};
}

TEST(OverOperator, IsAssociativeOnRandomPremultipliedInputs) {
  std::mt19937 rng(1234);
  for (int i = 0; i < 10000; ++i) {
    const Rgba a = random_premultiplied(rng), b = random_premultiplied(rng), c = random_premultiplied(rng);
    const Rgba left = over(over(a, b), c), right = over(a, over(b, c));
    EXPECT_NEAR(left.r, right.r, 1e-12);
    EXPECT_NEAR(left.g, right.g, 1e-12);
    EXPECT_NEAR(left.b, right.b, 1e-12);
    EXPECT_NEAR(left.a, right.a, 1e-12);
  }
}

TEST(OverOperator, TransparentIsIdentityAndOpaqueHidesWhatIsBehind) {
  const Rgba clear{}, red{0.7, 0, 0, 0.7}, opaque{0.1, 0.2, 0.3, 1.0};
  const Rgba a = over(clear, red), b = over(red, clear), c = over(opaque, red);
  EXPECT_DOUBLE_EQ(a.r, red.r);
  EXPECT_DOUBLE_EQ(b.a, red.a);
  EXPECT_DOUBLE_EQ(c.r, opaque.r);
  EXPECT_DOUBLE_EQ(c.a, 1.0);
}

TEST(OpacityCorrection, TwoHalfStepsEqualOneFullStep) {
  for (double o : {1e-6, 0.01, 0.3, 0.5, 0.9, 0.999999}) {
    for (double step : {0.25, 0.5, 1.0, 2.0}) {
      const double full = corrected_opacity(o, step), half = corrected_opacity(o, step / 2);
      const Rgba h{0.4 * half, 0.2 * half, 0.9 * half, half};
      const Rgba two = over(h, h);
      EXPECT_NEAR(two.a, full, 1e-12) << "O=" << o << " step=" << step;
      EXPECT_NEAR(two.r, 0.4 * full, 1e-12);
    }
  }
}

TEST(OpacityCorrection, MatchesThePowerForm) {
  for (double o : {1e-6, 0.2, 0.5, 0.999}) {
    for (double step : {0.0625, 0.5, 3.0}) {
      EXPECT_NEAR(corrected_opacity(o, step), 1.0 - std::pow(1.0 - o, step), 1e-12);
    }
  }
}

TEST(DifferentialOpacity, IsFiniteAtTheExtremes) {
  EXPECT_EQ(differential_opacity(0.0), 0.0);
  EXPECT_NEAR(differential_opacity(1e-12), 1e-12, 1e-20);
  EXPECT_TRUE(std::isfinite(differential_opacity(1.0)));
  EXPECT_TRUE(std::isfinite(differential_opacity(1.0 - 1e-16)));
  EXPECT_EQ(differential_opacity(std::nan("")), 0.0);
  for (ExponentialModel m : {ExponentialModel::Exact, ExponentialModel::Taylor}) {
    const double a = segment_alpha(differential_opacity(1.0), 1.0 / 16, m);
    EXPECT_TRUE(std::isfinite(a));
    EXPECT_NEAR(a, 1.0, 1e-12);
  }
}

// The sweep's cheaper 1 - e^-d agrees with expm1 to a few ulps everywhere:
// tiny depths, both sides of the switch at 1/4, opaque depths, the extremes.
TEST(OpacityOfDepth, AgreesWithExpm1ToAFewUlps) {
  std::vector<double> depths = {0.0,
                                1e-300,
                                1e-17,
                                1e-9,
                                0.02,
                                0.2499999999,
                                0.25,
                                0.2500000001,
                                1,
                                10,
                                745,
                                1e300,
                                std::numeric_limits<double>::infinity()};
  for (double d = 1e-12; d < 60; d *= 1.01) depths.push_back(d);
  for (const double d : depths) {
    const double want = -std::expm1(-d), got = opacity_of_depth(d);
    EXPECT_LE(std::abs(got - want), 4e-16 * want) << "depth " << d;
    EXPECT_LE(got, 1.0) << "depth " << d;
  }
  EXPECT_TRUE(std::isnan(opacity_of_depth(std::nan(""))));
  EXPECT_NEAR(opacity_of_depth(-1e-3), -std::expm1(1e-3), 1e-18);
}

TEST(SlabFormulas, TaylorApproachesExactForSmallSteps) {
  for (double o : {0.01, 0.5}) {
    EXPECT_NEAR(slab_intensity_taylor(1.0, o, 10.0, 1e-4), slab_intensity_exact(1.0, o, 10.0), 1e-4);
  }
}

}  // namespace
}  // namespace pvr
