#pragma once
// A triangulated irregular network over a height field's grid: vertices are
// grid points (column, row) and take their heights from the DEM.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace pvr {

struct Tin {
  std::vector<glm::ivec2> vertices;  // (column, row) grid points
  // Indices into vertices, counter-clockwise in (column, row) coordinates:
  // (c1 - c0)(r2 - r0) - (r1 - r0)(c2 - c0) > 0.
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// A grid point as one number: the key of every map from grid points to vertices.
inline std::uint64_t grid_point_key(glm::ivec2 p) {
  return (std::uint64_t(std::uint32_t(p.x)) << 32) | std::uint32_t(p.y);
}

// Appends a triangle with its own three vertices (no sharing: what the checker
// and the preview need, at no lookup cost while a simplifier emits).
inline void append_triangle(Tin& tin, glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) {
  const auto n = std::uint32_t(tin.vertices.size());
  tin.vertices.insert(tin.vertices.end(), {a, b, c});
  tin.triangles.push_back({n, n + 1, n + 2});
}

}  // namespace pvr
