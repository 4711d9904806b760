#pragma once
// Generated DEMs for the TIN tests: the extremes (flat, a spike, a ridge, a
// step, white noise, 2x2, 2xN, Nx2, huge heights) and NODATA islands.
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "pvr/io/height_field.hpp"

namespace pvr::test {

inline HeightField generated(int w, int h, const std::function<double(int, int)>& f) {
  HeightField d;
  d.allocate(w, h, "generated " + std::to_string(w) + "x" + std::to_string(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      d.heights[d.index(x, y)] = f(x, y);
      d.valid[d.index(x, y)] = 1;
    }
  return d;
}

// Islands of NODATA: a ring of holes, a lone valid sample, a hole on the border.
inline HeightField with_nodata(HeightField d) {
  for (int y = 0; y < d.height; ++y)
    for (int x = 0; x < d.width; ++x) {
      const double r = std::hypot(x - d.width / 2.0, y - d.height / 2.0);
      const bool ring = std::abs(r - d.width / 4.0) < 1.6 && (x + y) % 7 != 0;  // broken ring: holes and pinches
      const bool corner = x + y < 3;
      if (ring || corner) d.valid[d.index(x, y)] = 0;
    }
  if (d.width > 6 && d.height > 6) {  // a lone valid sample amid NODATA
    for (int y = 1; y <= 3; ++y)
      for (int x = d.width - 4; x <= d.width - 2; ++x) d.valid[d.index(x, y)] = (x == d.width - 3 && y == 2) ? 1 : 0;
  }
  d.description += " with NODATA";
  return d;
}

inline std::vector<HeightField> generated_terrains() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> noise(-5, 5);
  return {
      generated(20, 15, [](int, int) { return 7.0; }),                                   // flat
      generated(21, 21, [](int x, int y) { return x == 10 && y == 10 ? 100.0 : 0.0; }),  // a single spike
      generated(30, 20, [](int x, int) { return 50.0 - 4.0 * std::abs(x - 15); }),       // a ridge
      generated(25, 25, [](int x, int) { return x < 12 ? 0.0 : 30.0; }),                 // a step fault
      generated(24, 18, [&](int, int) { return noise(rng); }),                           // white noise
      generated(2, 2, [](int x, int y) { return double(x * 3 + y); }),                   // 2x2
      generated(2, 40, [](int, int y) { return std::sin(y * 0.7) * 10; }),               // 2 x N
      generated(40, 2, [](int x, int) { return std::cos(x * 0.5) * 10; }),               // N x 2
      generated(30, 30, [](int x, int y) { return 1e6 + 0.01 * (x * x + y * y); }),      // huge heights
  };
}

}  // namespace pvr::test
