#pragma once
// A rotation animation: the frames' angles about one axis (`--rotate`, and
// pvrsh's `render rotation`), for volumes and meshes alike.
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace pvr {

// "X,Y,Z" and "S,E:N": N frames at S + i (E - S) / N degrees, i = 0..N-1, so
// "0,360:72" is a full turn in 5-degree steps without repeating 0.
struct Rotation {
  glm::dvec3 axis{0, 1, 0};
  double start_degrees = 0, end_degrees = 0;
  int frames = 1;
  std::vector<double> angles() const;
};
Rotation parse_rotation(const std::string& axis, const std::string& range);

}  // namespace pvr
