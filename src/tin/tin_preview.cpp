#include "pvr/tin/tin_preview.hpp"

#include <algorithm>
#include <cmath>

namespace pvr {

Image tin_preview(const HeightField& dem, const Tin& tin) {
  const int scale = std::max(1, 800 / std::max(1, dem.width));
  Image image(dem.width * scale, dem.height * scale);
  // Hill shading: light from the north-west, 45 degrees up; slopes in height per sample,
  // exaggerated so that a 1% relief still shows.
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < dem.heights.size(); ++i)
    if (dem.valid[i]) lo = std::min(lo, dem.heights[i]), hi = std::max(hi, dem.heights[i]);
  const double relief = hi > lo ? hi - lo : 1.0;
  const double exaggeration = 0.2 * std::max(dem.width, dem.height) / relief;
  const auto h = [&](int x, int y) {
    x = std::clamp(x, 0, dem.width - 1), y = std::clamp(y, 0, dem.height - 1);
    return dem.is_valid(x, y) ? dem.at(x, y) : lo;
  };
  const glm::dvec3 light = glm::normalize(glm::dvec3(-1, -1, 1.4));
  for (int y = 0; y < dem.height; ++y)
    for (int x = 0; x < dem.width; ++x) {
      Pixel colour;
      if (!dem.is_valid(x, y)) {
        colour = {0.05f, 0.08f, 0.25f, 1.0f};
      } else {
        const double gx = (h(x + 1, y) - h(x - 1, y)) * 0.5 * exaggeration;
        const double gy = (h(x, y + 1) - h(x, y - 1)) * 0.5 * exaggeration;
        const double shade = std::max(0.0, glm::dot(glm::normalize(glm::dvec3(-gx, -gy, 1)), light));
        const double tint = 0.35 + 0.65 * (h(x, y) - lo) / relief;  // higher is lighter
        const float v = float(0.15 + 0.85 * shade * tint);
        colour = {v, v, v, 1.0f};
      }
      for (int sy = 0; sy < scale; ++sy)
        for (int sx = 0; sx < scale; ++sx) image.at(x * scale + sx, y * scale + sy) = colour;
    }
  // Edges, sample centres joined; each drawn once per triangle that has it (same colour).
  const Pixel red{0.9f, 0.1f, 0.1f, 1.0f};
  const auto centre = [&](glm::ivec2 p) { return glm::dvec2(p) * double(scale) + 0.5 * scale; };
  for (const auto& t : tin.triangles)
    for (int k = 0; k < 3; ++k) {
      const glm::dvec2 a = centre(tin.vertices[t[std::size_t(k)]]),
                       b = centre(tin.vertices[t[std::size_t((k + 1) % 3)]]);
      const int steps = int(std::ceil(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)))) + 1;
      for (int s = 0; s <= steps; ++s) {
        const glm::dvec2 q = a + (b - a) * (double(s) / steps);
        const int px = std::clamp(int(q.x), 0, image.width() - 1), py = std::clamp(int(q.y), 0, image.height() - 1);
        image.at(px, py) = red;
      }
    }
  return image;
}

}  // namespace pvr
