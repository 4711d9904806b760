#include "active_tets.hpp"

#include <algorithm>

namespace pvr::sweep_detail {

ActiveTet make_active(const TetMesh& mesh, const MeshCamera& camera, const std::vector<ScreenVertex>& screen,
                      std::uint32_t t) {
  const auto& tet = mesh.tets[t];
  ActiveTet a{t, {0, 1, 2, 3}, {}, {}};
  for (int i = 0; i < 4; ++i) {
    a.s[i] = screen[tet[std::size_t(i)]];
    a.q[i] = camera.attribute(mesh.scalars[tet[std::size_t(i)]], a.s[i].w);
  }
  // Insertion sort of four by (y, vertex index).
  for (int i = 1; i < 4; ++i)
    for (int j = i; j > 0; --j) {
      const int u = a.order[j - 1], v = a.order[j];
      if (!before(a.s[v].y, tet[std::size_t(v)], a.s[u].y, tet[std::size_t(u)])) break;
      std::swap(a.order[j - 1], a.order[j]);
    }
  return a;
}

std::int64_t count_edges_crossing(const TetMesh& mesh, const std::vector<ActiveTet>& active, double y) {
  std::vector<std::uint64_t> edges;
  for (const ActiveTet& a : active) {
    const auto& t = mesh.tets[a.tet];
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const double lo = std::min(a.s[i].y, a.s[j].y), hi = std::max(a.s[i].y, a.s[j].y);
        if (lo <= y && y < hi) {
          const std::uint32_t u = std::min(t[std::size_t(i)], t[std::size_t(j)]),
                              v = std::max(t[std::size_t(i)], t[std::size_t(j)]);
          edges.push_back(std::uint64_t(u) << 32 | v);
        }
      }
  }
  std::sort(edges.begin(), edges.end());
  return std::int64_t(std::unique(edges.begin(), edges.end()) - edges.begin());
}

}  // namespace pvr::sweep_detail
