#pragma once
// The tetrahedra around a vertex, walked through the faces they share there
// instead of stored: a stored incidence list costs 16 bytes a tetrahedron
// (issue 15), the walk needs one incident tetrahedron to start from. The
// tetrahedra around a vertex are face-connected unless the mesh is pinched
// there (two fans meeting only at the vertex); finish_tet_mesh records one
// tetrahedron of each fan of such a vertex in TetMesh::pinched_fans.
#include <cstdint>
#include <vector>

#include "pvr/irregular/tet_mesh.hpp"

namespace pvr {

class VertexStar {
 public:
  // Every tetrahedron incident to v, each once; `seed` is one of them.
  const std::vector<std::uint32_t>& collect(const TetMesh& mesh, std::uint32_t v, std::uint32_t seed);

  // The pieces of collect(), for finish_tet_mesh's search for fans.
  void clear();
  void add_fan(const TetMesh& mesh, std::uint32_t v, std::uint32_t seed);
  bool contains(std::uint32_t t) const {
    if (!table_.empty()) return table_contains(t);
    bool found = false;  // no early exit: the compiler vectorises the loop
    for (const std::uint32_t u : star_) found |= u == t;
    return found;
  }
  const std::vector<std::uint32_t>& tets() const { return star_; }

  std::size_t bytes() const { return (star_.capacity() + stack_.capacity() + table_.capacity()) * sizeof(std::uint32_t); }

 private:
  // A star holds about 20 tetrahedra, where a linear search beats any set;
  // past kLinearLimit (a vertex many cells meet at) an open-addressing table
  // keeps the walk linear in the star's size instead of quadratic.
  static constexpr std::size_t kLinearLimit = 64;
  void insert(std::uint32_t t);
  bool table_contains(std::uint32_t t) const;
  void table_insert(std::uint32_t t);
  std::vector<std::uint32_t> star_, stack_, table_;  // table_ empty while searching linearly
};

}  // namespace pvr
