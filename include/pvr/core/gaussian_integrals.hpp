#pragma once
// Special functions for integrating light through a linearly varying
// extinction: the transmittance after u is exp(-(a u + b u^2)), and its integral
// has a closed form in the scaled complementary error function (b > 0) or in
// Dawson's function (b < 0). Both are written so that no intermediate overflows.
namespace pvr {

// erfcx(y) = exp(y^2) erfc(y), for y >= 0 (relative error ~1e-14).
double erfcx(double y);

// Dawson's integral D(x) = exp(-x^2) * integral_0^x exp(t^2) dt, for any x
// (Rybicki's exponentially convergent sum; relative error ~1e-15).
double dawson(double x);

// integral_0^length exp(-(a u + b u^2)) du for a >= 0, a + 2 b length >= 0
// (extinction non-negative along the segment), length >= 0. `one_minus` gets
// integral_0^length (1 - exp(-(a u + b u^2))) du, computed without
// cancellation when the optical depth is small.
double transmittance_integral(double a, double b, double length, double* one_minus = nullptr);

}  // namespace pvr
