#pragma once
// The tetrahedra around a vertex, walked through the faces they share there
// instead of stored: a stored incidence list costs 16 bytes a tetrahedron
// (issue 15), the walk needs one incident tetrahedron to start from. The
// tetrahedra around a vertex are face-connected unless the mesh is pinched
// there (two fans meeting only at the vertex); finish_tet_mesh records one
// tetrahedron of each fan of such a vertex in TetMesh::pinched_fans.
#include <cstdint>
#include <vector>

#include "pvr/irregular/mesh/tet_mesh.hpp"

namespace pvr {

class VertexStar {
 public:
  // Every tetrahedron incident to v, each once; `seed` is one of them.
  const std::vector<std::uint32_t>& collect(const TetMesh& mesh, std::uint32_t v, std::uint32_t seed);

  // The pieces of collect(), for finish_tet_mesh's search for fans.
  void clear();
  void add_fan(const TetMesh& mesh, std::uint32_t v, std::uint32_t seed);
  bool contains(std::uint32_t t) const { return (t >> 6) < seen_.size() && ((seen_[t >> 6] >> (t & 63)) & 1); }
  const std::vector<std::uint32_t>& tets() const { return star_; }

  std::size_t bytes() const {
    return (star_.capacity() + stack_.capacity()) * sizeof(std::uint32_t) + seen_.capacity() * sizeof(std::uint64_t);
  }

 private:
  void insert(std::uint32_t t) {
    star_.push_back(t);
    seen_[t >> 6] |= std::uint64_t(1) << (t & 63);
  }
  std::vector<std::uint32_t> star_, stack_;
  // A bit a tetrahedron of the mesh, set for those in star_ (and cleared
  // through star_): membership in constant time however many tetrahedra meet
  // at the vertex, for an eighth of a byte a tetrahedron per walker (a thread's).
  std::vector<std::uint64_t> seen_;
};

}  // namespace pvr
