#include "band_planner.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

namespace pvr::sweep_detail {
namespace {

// The cost model, calibrated on the Blunt Fin (2 cores): an event, a
// tetrahedron's segments on one row, each pixel a tetrahedron covers on it,
// and each row's own pixels.
constexpr double kMicrosecondsPerEvent = 0.6;
constexpr double kMicrosecondsPerTetRow = 0.06;
constexpr double kMicrosecondsPerTetPixel = 0.01;
constexpr double kMicrosecondsPerRow = 1e-3;

}  // namespace

std::pair<int, int> covered_rows(const TetMesh& mesh, const MeshCamera& camera, int height) {
  double ymin = INFINITY, ymax = -INFINITY;
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 p{(c & 1) ? mesh.hi.x : mesh.lo.x, (c & 2) ? mesh.hi.y : mesh.lo.y,
                       (c & 4) ? mesh.hi.z : mesh.lo.z};
    if (camera.perspective() && !(camera.camera_depth(p) > 0.0)) return {0, height};
    const double y = camera.screen(p).y;
    ymin = std::min(ymin, y), ymax = std::max(ymax, y);
  }
  const int lo = int(std::clamp(std::floor(ymin - 0.5), 0.0, double(height)));
  const int hi = int(std::clamp(std::ceil(ymax + 0.5), 0.0, double(height)));
  return {lo, hi};
}

void project_vertices(const TetMesh& mesh, const MeshCamera& camera, int threads, std::vector<ScreenVertex>& screen) {
  const std::size_t nv = mesh.positions.size();
  screen.resize(nv);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t v = 0; v < nv; ++v) screen[v] = camera.screen(mesh.positions[v]);
}

std::vector<int> balanced_bands(const TetMesh& mesh, const MeshCamera& camera, int row_lo, int row_hi, int bands,
                                int threads, const std::vector<ScreenVertex>& screen) {
  const std::size_t nv = mesh.positions.size();
  const double width = camera.camera().width();
  const int rows = row_hi - row_lo;
  // Row r's scanline is sample_y(r); a y range [lo, hi) holds rows ceil(lo - sample_y(0)) .. ceil(hi - sample_y(0))
  // - 1.
  const auto row_at = [&](double y) {
    return int(std::clamp(std::ceil(y - MeshCamera::sample_y(0)), double(row_lo), double(row_hi))) - row_lo;
  };
  std::vector<double> cost(std::size_t(rows) + 1, 0.0);
  std::vector<std::vector<double>> partial(std::size_t(threads), std::vector<double>(std::size_t(rows) + 1, 0.0));
#pragma omp parallel num_threads(threads)
  {
    std::vector<double>& d = partial[std::size_t(omp_get_thread_num())];
#pragma omp for schedule(static)
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
      double lo = INFINITY, hi = -INFINITY, left = INFINITY, right = -INFINITY;
      for (std::uint32_t v : mesh.tets[t]) {
        lo = std::min(lo, screen[v].y), hi = std::max(hi, screen[v].y);
        left = std::min(left, screen[v].x), right = std::max(right, screen[v].x);
      }
      const double pixels = std::clamp(std::min(right, width) - std::max(left, 0.0), 0.0, width);
      const double work = kMicrosecondsPerTetRow + kMicrosecondsPerTetPixel * pixels;
      d[std::size_t(row_at(lo))] += work;  // a difference array: + where it starts, - where it ends
      d[std::size_t(row_at(hi))] -= work;
    }
#pragma omp for schedule(static)
    for (std::size_t v = 0; v < nv; ++v) {
      const std::size_t r = std::size_t(row_at(screen[v].y));
      d[r] += kMicrosecondsPerEvent;  // an event: counted in its row, undone in the next
      d[std::min(r + 1, std::size_t(rows))] -= kMicrosecondsPerEvent;
    }
  }
  for (const auto& d : partial)
    for (std::size_t r = 0; r <= std::size_t(rows); ++r) cost[r] += d[r];
  for (std::size_t r = 1; r <= std::size_t(rows); ++r) cost[r] += cost[r - 1];  // per-row cost
  double total = 0;
  for (int r = 0; r < rows; ++r) total += std::max(0.0, cost[std::size_t(r)]) + kMicrosecondsPerRow;
  std::vector<int> bounds{row_lo};
  double sum = 0;
  for (int r = 0; r < rows && int(bounds.size()) < bands; ++r) {
    sum += std::max(0.0, cost[std::size_t(r)]) + kMicrosecondsPerRow;
    if (sum >= total * double(bounds.size()) / bands && row_lo + r + 1 > bounds.back())
      bounds.push_back(row_lo + r + 1);
  }
  if (bounds.back() != row_hi) bounds.push_back(row_hi);
  return bounds;
}

}  // namespace pvr::sweep_detail
