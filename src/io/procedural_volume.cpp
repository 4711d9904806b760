#include "pvr/io/procedural_volume.hpp"

#include <array>
#include <cmath>
#include <cstdint>

#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/io/header_lines.hpp"

namespace pvr {
namespace {

struct Blob {
  glm::vec3 centre;
  float sigma, amplitude;
};

// A fixed linear congruential sequence: identical on every machine and compiler.
class Lcg {
 public:
  float next() {
    state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
    return float((state_ >> 40) & 0xffffff) / float(0x1000000);
  }

 private:
  std::uint64_t state_ = 0x5eed;
};

std::array<Blob, 16> make_blobs() {
  std::array<Blob, 16> blobs{};
  Lcg random;
  for (Blob& b : blobs) {
    glm::vec3 c;
    do {
      c = glm::vec3(random.next(), random.next(), random.next()) * 1.4f - 0.7f;
    } while (glm::length(c) > 0.7f);
    b = {c, 0.06f + 0.10f * random.next(), 0.6f + 0.8f * random.next()};
  }
  return blobs;
}

}  // namespace

Volume make_blobs_volume(glm::ivec3 dims) {
  Volume volume;
  allocate_volume(volume, dims, "gen:blobs");
  const std::array<Blob, 16> blobs = make_blobs();
  constexpr float kRing = 0.78f, kTube = 0.05f;
#pragma omp parallel for schedule(dynamic, 1)
  for (int z = 0; z < dims.z; ++z) {
    for (int y = 0; y < dims.y; ++y) {
      for (int x = 0; x < dims.x; ++x) {
        // Normalised coordinates in [-1, 1] along each axis.
        const glm::vec3 p = glm::vec3(x, y, z) / glm::vec3(dims - 1) * 2.0f - 1.0f;
        float f = 0.0f;
        for (const Blob& b : blobs) {
          const glm::vec3 d = p - b.centre;
          const float r2 = glm::dot(d, d), s2 = b.sigma * b.sigma;
          if (r2 < 9.0f * s2) f += b.amplitude * std::exp(-r2 / s2);
        }
        // Interior ripples give the blobs internal structure worth shading.
        f *= 0.8f + 0.2f * std::sin(23.0f * p.x) * std::sin(19.0f * p.y) * std::sin(17.0f * p.z);
        const float ring = std::sqrt(p.x * p.x + p.y * p.y) - kRing;
        const float tube2 = ring * ring + p.z * p.z;
        if (tube2 < 9.0f * kTube * kTube) f += 0.5f * std::exp(-tube2 / (kTube * kTube));
        float v = 255.0f * std::min(1.0f, f);
        if (v < 2.0f) v = 0.0f;  // exact zeros: truly empty space
        volume.values[volume.index(x, y, z)] = v;
      }
    }
  }
  volume.update_range();
  volume.description =
      "gen:blobs:" + std::to_string(dims.x) + "x" + std::to_string(dims.y) + "x" + std::to_string(dims.z);
  return volume;
}

Volume make_procedural_volume(const std::string& spec) {
  // gen:NAME:SIZE
  const auto second = spec.find(':', 4);
  const std::string name = spec.substr(4, second == std::string::npos ? std::string::npos : second - 4);
  const std::string size = second == std::string::npos ? "128" : spec.substr(second + 1);
  if (name != "blobs" && name != "default") {
    throw input_error(spec, "unknown generated dataset '" + name + "', expected gen:blobs:SIZE (or gen:default:SIZE)");
  }
  glm::ivec3 dims;
  const std::vector<std::string> parts = split(size, 'x');
  if (parts.size() != 1 && parts.size() != 3) throw input_error(spec, "size '" + size + "', expected N or NXxNYxNZ");
  for (int a = 0; a < 3; ++a) {
    const std::string& t = parts[parts.size() == 1 ? 0 : a];
    const long long v = parse_integer(t).value_or(0);
    if (v < 2 || v > 8192) {
      throw input_error(spec, "size '" + t + "', expected an integer in 2..8192");
    }
    dims[a] = int(v);
  }
  return make_blobs_volume(dims);
}

}  // namespace pvr
