// The special functions behind exact segment integration, against values
// computed independently (long double erfc; mpmath at 40 digits), over the
// range the casters meet: tiny and huge optical depths, increasing and
// decreasing extinction.
#include <gtest/gtest.h>

#include <cmath>

#include "pvr/core/gaussian_integrals.hpp"
#include "pvr/irregular/integration/segment_integration.hpp"

namespace pvr {
namespace {

TEST(GaussianIntegrals, ErfcxMatchesItsDefinitionAndAsymptote) {
  for (double y : {0.0, 0.1, 0.5, 1.0, 3.0, 10.0, 24.9, 25.0, 26.0}) {
    const long double direct = std::exp((long double)y * y) * std::erfc((long double)y);
    EXPECT_NEAR(erfcx(y), double(direct), 2e-14 * double(direct)) << y;
  }
  // Far out: erfcx(y) -> 1 / (y sqrt(pi)), and no overflow.
  for (double y : {1e3, 1e8, 1e150}) EXPECT_NEAR(erfcx(y) * y * std::sqrt(M_PI), 1.0, 1e-6) << y;
}

// Reference values from mpmath at 40 digits: sqrt(pi)/2 exp(-x^2) erfi(x).
TEST(GaussianIntegrals, DawsonMatchesHighPrecisionValues) {
  const double table[][2] = {
      {-7.0, -0.072180974658236292028},  {-1.3, -0.4833975173848241246},   {-0.01, -0.0099993333599992383203},
      {0.19, 0.18549268702269874939},    {0.2, 0.19475103336802805989},    {0.0, 0},
      {0.015, 0.014997750202486982239},  {0.021, 0.020993827088956388957}, {0.3, 0.28263166502131191946},
      {0.92413, 0.54104422459258493993}, {2.0, 0.30134038892379196603},    {5.5, 0.092493232310754759967},
      {49.0, 0.010206207926525387588},   {51.0, 0.0098058073012195972657}, {300.0, 0.0016666759260802512004}};
  for (const auto& [x, d] : table) EXPECT_NEAR(dawson(x), d, 2e-15 * std::abs(d) + 1e-300) << x;
}

// (a, b, length, integral of exp(-(a u + b u^2)), integral of 1 - that), the
// integrals by mpmath's adaptive quadrature at 40 digits.
TEST(GaussianIntegrals, TransmittanceIntegralMatchesHighPrecisionQuadrature) {
  const double table[][5] = {{0.0, 0.0, 1.0, 1.0, 0.0},
                             {1e-09, 0.0, 1.0, 0.99999999950000000017, 4.9999999983333336452e-10},
                             {1.0, 0.0, 2.0, 0.86466471676338730811, 1.1353352832366126919},
                             {0.3, 0.2, 1.5, 1.0656294240832783931, 0.43437057591672160691},
                             {2.0, -0.5, 2.0, 0.63998807456540892568, 1.3600119254345910743},
                             {0.0, 1e-12, 3.0, 2.999999999991, 8.999999999975699819e-12},
                             {50.0, 0.0, 1.0, 0.02, 0.98},
                             {1.0, 300.0, 1.0, 0.049541398879872192976, 0.95045860112012780702},
                             {400.0, -150.0, 1.2, 0.0025047141176801896147, 1.197495285882319766},
                             {0.001, 0.0004, 1.0, 0.99936694923683612823, 0.00063305076316387176755},
                             {5.0, -2.5, 1.0, 0.25629214044352464774, 0.74370785955647535226},
                             {1e-06, 5e-07, 0.7, 0.69999969783342466982, 3.0216657528577104815e-7},
                             {30.0, 60.0, 0.5, 0.030015922818040045045, 0.46998407718195995496},
                             {0.5, 0.2, 1e-09, 9.9999999975000006226e-10, 2.5000000002500003112e-19}};
  for (const auto& [a, b, length, t, one_minus_t] : table) {
    double one_minus = -1;
    const double got = transmittance_integral(a, b, length, &one_minus);
    // The 6-point Gauss-Legendre range (optical depth 0.02..1) is good to ~1e-12.
    EXPECT_NEAR(got, t, 1e-11 * t + 1e-300) << a << " " << b << " " << length;
    EXPECT_NEAR(one_minus, one_minus_t, 1e-10 * one_minus_t + 1e-300) << a << " " << b << " " << length;
  }
}

// The exact closed forms against the numerical reference integral, for
// transfer functions with several control points and extreme opacities.
TEST(GaussianIntegrals, ExactSegmentsMatchTheReferenceIntegral) {
  const TransferFunction tf(
      {{0.0, {1, 0, 0}, 0.0}, {0.2, {0, 1, 0}, 0.999999}, {0.5, {0, 0, 1}, 0.001}, {1.0, {1, 1, 1}, 0.5}});
  const ExtinctionModel model(tf, 0.1);
  for (const auto& [s0, s1, length] : std::vector<std::array<double, 3>>{{0.0, 1.0, 1.0},
                                                                         {1.0, 0.0, 0.3},
                                                                         {0.1, 0.15, 1e-4},
                                                                         {0.45, 0.55, 2.0},
                                                                         {0.6, 0.6, 0.7},
                                                                         {0.9, 0.1, 1e-12},
                                                                         {0.2, 0.2, 5.0}}) {
    const Rgba e = integrate_exact(model, s0, s1, length), r = reference_integral(model, s0, s1, length);
    EXPECT_NEAR(e.a, r.a, 1e-9) << s0 << " " << s1 << " " << length;
    EXPECT_NEAR(e.r, r.r, 1e-9) << s0 << " " << s1 << " " << length;
    EXPECT_NEAR(e.g, r.g, 1e-9) << s0 << " " << s1 << " " << length;
    EXPECT_NEAR(e.b, r.b, 1e-9) << s0 << " " << s1 << " " << length;
    EXPECT_TRUE(e.a >= 0 && e.a <= 1);
  }
}

}  // namespace
}  // namespace pvr
