#include "pvr/io/procedural_height_field.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/core/strings.hpp"

namespace pvr {
namespace {

// A hash of integer lattice coordinates into [0, 1): the same on every machine.
double lattice_value(std::int64_t x, std::int64_t y, std::uint64_t seed) {
  std::uint64_t h = seed * 0x9E3779B97F4A7C15ull ^ std::uint64_t(x) * 0xBF58476D1CE4E5B9ull ^
                    std::uint64_t(y) * 0x94D049BB133111EBull;
  h ^= h >> 31;
  h *= 0xD6E8FEB86659FD93ull;
  h ^= h >> 32;
  return double(h >> 11) / double(1ull << 53);
}

double smooth_noise(double x, double y, std::uint64_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = std::int64_t(fx), iy = std::int64_t(fy);
  const auto fade = [](double t) { return t * t * (3 - 2 * t); };
  const double u = fade(x - fx), v = fade(y - fy);
  const double a = lattice_value(ix, iy, seed), b = lattice_value(ix + 1, iy, seed);
  const double c = lattice_value(ix, iy + 1, seed), d = lattice_value(ix + 1, iy + 1, seed);
  return (a + (b - a) * u) * (1 - v) + (c + (d - c) * u) * v;
}

// Fractional Brownian motion: features from a quarter of the grid down to two samples.
double fractal(double x, double y, int size, std::uint64_t seed) {
  double sum = 0, amplitude = 1, frequency = 4.0 / size, norm = 0;
  for (int octave = 0; octave < 8; ++octave) {
    sum += amplitude * smooth_noise(x * frequency, y * frequency, seed + std::uint64_t(octave));
    norm += amplitude;
    amplitude *= 0.5;
    frequency *= 2;
  }
  return 1000.0 * sum / norm;
}

}  // namespace

bool is_procedural_height_field(const std::string& spec) { return spec.rfind("gen:", 0) == 0; }

bool names_procedural_height_field(const std::string& spec) {
  if (!is_procedural_height_field(spec)) return false;
  const std::string kind =
      spec.substr(4, spec.find(':', 4) == std::string::npos ? std::string::npos : spec.find(':', 4) - 4);
  for (const char* k : {"fractal", "flat", "spike", "ridge", "step", "noise", "islands"})
    if (kind == k) return true;
  return false;
}

HeightField make_procedural_height_field(const std::string& spec) {
  const auto parts = split(spec, ':');
  const auto bad = [&](const std::string& why) {
    return InputError(spec + ": " + why +
                      " (expected gen:KIND:WxH[:SEED], KIND fractal|flat|spike|ridge|step|noise|islands)");
  };
  if (parts.size() < 3 || parts.size() > 4) throw bad("wrong number of fields");
  const auto dims = split(parts[2], 'x');
  if (dims.size() != 2) throw bad("size is not WxH");
  const auto w = parse_integer(dims[0]), h = parse_integer(dims[1]);
  if (!w || !h || *w < 1 || *h < 1 || double(*w) * double(*h) > 4e8) throw bad("size out of range");
  std::uint64_t seed = 1;
  if (parts.size() == 4) {
    const auto s = parse_integer(parts[3]);
    if (!s || *s < 0) throw bad("seed is not a non-negative integer");
    seed = std::uint64_t(*s);
  }
  const std::string& kind = parts[1];
  const int width = int(*w), height = int(*h), size = std::max(width, height);
  HeightField dem;
  dem.allocate(width, height, spec);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double z;
      bool valid = true;
      if (kind == "fractal") {
        z = fractal(x, y, size, seed);
      } else if (kind == "flat") {
        z = 100;
      } else if (kind == "spike") {
        z = (x == width / 2 && y == height / 2) ? 500.0 : 100.0;
      } else if (kind == "ridge") {
        z = 500.0 - 10.0 * std::abs(x - width / 2);
      } else if (kind == "step") {
        z = x < width / 2 ? 0.0 : 30.0;
      } else if (kind == "noise") {
        z = 10.0 * lattice_value(x, y, seed) - 5.0;
      } else if (kind == "islands") {
        z = fractal(x, y, size, seed);
        valid = z > 430.0 && x >= 2 && y >= 1;
      } else {
        throw bad("unknown kind '" + kind + "'");
      }
      dem.heights[dem.index(x, y)] = z;
      dem.valid[dem.index(x, y)] = valid ? 1 : 0;
    }
  }
  return dem;
}

}  // namespace pvr
