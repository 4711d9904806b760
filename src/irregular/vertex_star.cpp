#include "pvr/irregular/vertex_star.hpp"

#include <algorithm>
#include <bit>

namespace pvr {

namespace {
constexpr std::uint32_t kEmptySlot = 0xffffffffu;  // no tetrahedron has this index (TetSlotMap's rule)
std::size_t slot_of(std::uint32_t t, std::size_t mask) { return (std::size_t(t) * 0x9E3779B1u) & mask; }
}  // namespace

void VertexStar::clear() {
  star_.clear();
  table_.clear();
}

bool VertexStar::table_contains(std::uint32_t t) const {
  const std::size_t mask = table_.size() - 1;
  for (std::size_t i = slot_of(t, mask);; i = (i + 1) & mask) {
    if (table_[i] == t) return true;
    if (table_[i] == kEmptySlot) return false;
  }
}

void VertexStar::table_insert(std::uint32_t t) {
  const std::size_t mask = table_.size() - 1;
  std::size_t i = slot_of(t, mask);
  while (table_[i] != kEmptySlot) i = (i + 1) & mask;
  table_[i] = t;
}

void VertexStar::insert(std::uint32_t t) {
  star_.push_back(t);
  if (star_.size() <= kLinearLimit) return;
  if (table_.empty() || 2 * star_.size() > table_.size()) {  // (re)build at most half full
    table_.assign(std::bit_ceil(4 * star_.size()), kEmptySlot);  // a power of two: slots by mask
    for (const std::uint32_t u : star_) table_insert(u);
  } else {
    table_insert(t);
  }
}

// Depth first from seed across the three faces of each tetrahedron that
// contain v (face k is opposite local vertex k).
void VertexStar::add_fan(const TetMesh& mesh, std::uint32_t v, std::uint32_t seed) {
  if (!star_.empty() && contains(seed)) return;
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
