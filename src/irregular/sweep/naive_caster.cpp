#include "pvr/irregular/sweep/naive_caster.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <mutex>

#include <omp.h>

#include "pvr/core/error.hpp"
#include "pvr/irregular/sweep/sweep_caster.hpp"

namespace pvr {
namespace {

// A tetrahedron in world space (relative to the mesh centre): inside is
// normal[k] . x <= offset[k] for its four faces, and the scalar is linear.
struct WorldTet {
  glm::dvec3 normal[4];
  double offset[4];
  glm::dvec3 gradient;
  double scalar_at_origin, scalar_lo, scalar_hi;
  double x_lo, x_hi;  // screen box, columns
};

struct Stretch {
  double t0, t1, s0, s1;
};

WorldTet make_world_tet(const TetMesh& mesh, const MeshCamera& camera, std::uint32_t t) {
  WorldTet w{};
  const auto& tet = mesh.tets[t];
  glm::dvec3 p[4];
  double s[4];
  for (int i = 0; i < 4; ++i) {
    p[i] = mesh.positions[tet[std::size_t(i)]] - camera.centre();
    s[i] = mesh.scalars[tet[std::size_t(i)]];
  }
  static constexpr int kFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};  // outward, counter-clockwise
  for (int k = 0; k < 4; ++k) {
    const glm::dvec3 a = p[kFaces[k][0]], b = p[kFaces[k][1]], c = p[kFaces[k][2]];
    w.normal[k] = glm::cross(b - a, c - a);
    w.offset[k] = glm::dot(w.normal[k], a);
  }
  // Scalar gradient from the three edges at vertex 0 (Cramer's rule).
  const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0], e3 = p[3] - p[0];
  const double det = glm::dot(e1, glm::cross(e2, e3));
  w.gradient =
      ((s[1] - s[0]) * glm::cross(e2, e3) + (s[2] - s[0]) * glm::cross(e3, e1) + (s[3] - s[0]) * glm::cross(e1, e2)) /
      det;
  w.scalar_at_origin = s[0] - glm::dot(w.gradient, p[0]);
  w.scalar_lo = std::min({s[0], s[1], s[2], s[3]});
  w.scalar_hi = std::max({s[0], s[1], s[2], s[3]});
  w.x_lo = INFINITY, w.x_hi = -INFINITY;
  for (const auto& q : p) {
    const double x = camera.screen(q + camera.centre()).x;
    w.x_lo = std::min(w.x_lo, x), w.x_hi = std::max(w.x_hi, x);
  }
  return w;
}

}  // namespace

Image render_mesh_reference(const TetMesh& mesh, const TransferFunction& tf, const MeshCamera& camera,
                            const MeshRenderSettings& settings, MeshFrameStats* stats_out,
                            const MeshProgress& progress) {
  settings.validate();
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  const Camera& cam = camera.camera();
  const int width = cam.width(), height = cam.height();
  Image image(width, height);
  MeshFrameStats stats;
  stats.unit_length = settings.unit_length > 0 ? settings.unit_length : default_unit_length(mesh);
  const ExtinctionModel model(tf, stats.unit_length);

  const bool drawable = !mesh.tets.empty() && camera.mesh_in_front(mesh);
  // Tetrahedra binned by the rows their screen box reaches (a margin of one pixel).
  std::vector<WorldTet> tets;
  std::vector<std::vector<std::uint32_t>> rows(std::size_t(height), std::vector<std::uint32_t>{});
  if (drawable) {
    tets.reserve(mesh.tets.size());
    for (std::uint32_t t = 0; t < mesh.tets.size(); ++t) {
      tets.push_back(make_world_tet(mesh, camera, t));
      double y_lo = INFINITY, y_hi = -INFINITY;
      for (std::uint32_t v : mesh.tets[t]) {
        const double y = camera.screen(mesh.positions[v]).y;
        y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
      }
      const int r0 = int(std::clamp(std::floor(y_lo) - 1.0, 0.0, double(height)));
      const int r1 = int(std::clamp(std::ceil(y_hi) + 1.0, 0.0, double(height)));
      for (int r = r0; r < r1; ++r) rows[std::size_t(r)].push_back(t);
    }
  }
  std::uint64_t intervals = 0, covered = 0;
  std::size_t rows_done = 0;
  std::mutex progress_mutex;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : intervals, covered) \
    num_threads(settings.threads > 0 ? settings.threads : omp_get_max_threads())
  for (int row = 0; row < height; ++row) {
    std::vector<Stretch> stretches;
    for (int col = 0; col < width; ++col) {
      const double px = MeshCamera::sample_x(col), py = MeshCamera::sample_y(row);
      const Ray ray = cam.ray(px, py);
      stretches.clear();
      for (std::uint32_t t : rows[std::size_t(row)]) {
        const WorldTet& w = tets[t];
        if (px < w.x_lo - 1.0 || px > w.x_hi + 1.0) continue;
        // Clip the ray by the four half-spaces.
        double t0 = camera.perspective() ? 0.0 : -INFINITY, t1 = INFINITY;
        bool miss = false;
        for (int k = 0; k < 4 && !miss; ++k) {
          const double denom = glm::dot(w.normal[k], ray.direction);
          const double num = w.offset[k] - glm::dot(w.normal[k], ray.origin);
          if (denom == 0.0) {
            miss = num < 0.0;
          } else if (denom > 0.0) {
            t1 = std::min(t1, num / denom);
          } else {
            t0 = std::max(t0, num / denom);
          }
        }
        if (miss || !(t0 < t1)) continue;
        const auto scalar = [&](double t) {
          return std::clamp(w.scalar_at_origin + glm::dot(w.gradient, ray.origin + ray.direction * t), w.scalar_lo,
                            w.scalar_hi);
        };
        stretches.push_back({t0, t1, scalar(t0), scalar(t1)});
      }
      if (stretches.empty()) continue;
      ++covered;
      std::sort(stretches.begin(), stretches.end(), [](const Stretch& a, const Stretch& b) { return a.t0 < b.t0; });
      Rgba acc;
      for (const Stretch& s : stretches) {
        ++intervals;
        composite_over(acc, reference_integral(model, s.s0, s.s1, s.t1 - s.t0));
      }
      image.at(col, row) = Pixel{float(acc.r), float(acc.g), float(acc.b), float(acc.a)};
    }
    if (progress) {
      const std::lock_guard lock(progress_mutex);
      progress(++rows_done, std::size_t(height));
    }
  }
  stats.intervals = intervals;
  stats.pixels_covered = covered;
  stats.working_bytes = tets.capacity() * sizeof(WorldTet);
  for (const auto& r : rows) stats.working_bytes += r.capacity() * sizeof(std::uint32_t);
  stats.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  stats.cpu_seconds = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  if (stats_out) *stats_out = std::move(stats);
  return image;
}

}  // namespace pvr
