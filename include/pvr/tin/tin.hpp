#pragma once
// A triangulated irregular network over a height field's grid: vertices are
// grid points (column, row) and take their heights from the DEM.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace pvr {

struct Tin {
  std::vector<glm::ivec2> vertices;                       // (column, row) grid points
  // Indices into vertices, counter-clockwise in (column, row) coordinates:
  // (c1 - c0)(r2 - r0) - (r1 - r0)(c2 - c0) > 0.
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

}  // namespace pvr
