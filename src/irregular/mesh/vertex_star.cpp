#include "pvr/irregular/mesh/vertex_star.hpp"

#include <algorithm>

namespace pvr {

void VertexStar::clear() {
  for (const std::uint32_t t : star_) seen_[t >> 6] &= ~(std::uint64_t(1) << (t & 63));
  star_.clear();
}

// Depth first from seed across the three faces of each tetrahedron that
// contain v (face k is opposite local vertex k).
void VertexStar::add_fan(const TetMesh& mesh, std::uint32_t v, std::uint32_t seed) {
  if (seen_.size() * 64 < mesh.tets.size()) {  // a larger mesh than the last: no bits are set then
    clear();
    seen_.assign((mesh.tets.size() + 63) / 64, 0);
  }
  if (contains(seed)) return;
  insert(seed);
  stack_.assign(1, seed);
  while (!stack_.empty()) {
    const std::uint32_t t = stack_.back();
    stack_.pop_back();
    const auto& tet = mesh.tets[t];
    for (int k = 0; k < 4; ++k) {
      if (tet[std::size_t(k)] == v) continue;
      const std::int32_t n = mesh.neighbours[t][std::size_t(k)];
      if (n < 0 || contains(std::uint32_t(n))) continue;
      insert(std::uint32_t(n));
      stack_.push_back(std::uint32_t(n));
    }
  }
}

const std::vector<std::uint32_t>& VertexStar::collect(const TetMesh& mesh, std::uint32_t v, std::uint32_t seed) {
  clear();
  add_fan(mesh, v, seed);
  if (!mesh.pinched_fans.empty()) {
    const auto first = std::lower_bound(mesh.pinched_fans.begin(), mesh.pinched_fans.end(), std::pair{v, 0u});
    for (auto it = first; it != mesh.pinched_fans.end() && it->first == v; ++it) add_fan(mesh, v, it->second);
  }
  return star_;
}

}  // namespace pvr
