// TetGen's .node and .ele files (either name): the points, the first point
// attribute as the scalar, and the tetrahedra's corner nodes (of 4 or 10).
#include "pvr/core/error.hpp"
#include "pvr/core/file_names.hpp"
#include "pvr/io/binary_data.hpp"
#include "pvr/io/text_tokens.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"

namespace pvr {

TetMesh read_tetgen(const std::string& path) {
  const std::string stem = file_stem(path), node_path = stem + ".node", ele_path = stem + ".ele";
  TetMesh m;
  m.description = stem + ".{node,ele}";
  long long first_index = 0;
  {
    const auto bytes = read_file_bytes(node_path);
    TextTokens in(bytes, node_path, TextTokens::Places::Lines, true);
    const long long n = in.integer("the point count", 0, kMaxMeshElements);
    if (in.integer("the dimension", 3, 3) != 3) throw in.error("expected dimension 3");
    const long long attributes = in.integer("the attribute count", 0, 1 << 20);
    const long long markers = in.integer("the boundary-marker flag (0 or 1)", 0, 1);
    if (attributes < 1) throw in.error("the points have no attribute: the first attribute is the scalar to render");
    check_room(std::uint64_t(n), 2.0 * double(4 + attributes + markers), in.remaining(), node_path, "the points");
    m.positions.resize(std::size_t(n));
    m.scalars.resize(std::size_t(n));
    for (long long i = 0; i < n; ++i) {
      const long long index = in.integer("the index of point " + std::to_string(i), 0, kMaxMeshElements);
      if (i == 0) first_index = index;
      if (index != first_index + i)
        throw in.error("points must be numbered in order; expected " + std::to_string(first_index + i));
      m.positions[std::size_t(i)] = {in.real("x"), in.real("y"), in.real("z")};
      m.scalars[std::size_t(i)] = in.real("the first attribute");
      for (long long a = 1; a < attributes; ++a) in.real("attribute " + std::to_string(a));
      if (markers) in.integer("the boundary marker", -kMaxMeshElements, kMaxMeshElements);
    }
  }
  {
    const auto bytes = read_file_bytes(ele_path);
    TextTokens in(bytes, ele_path, TextTokens::Places::Lines, true);
    const long long n = in.integer("the tetrahedron count", 0, kMaxMeshElements);
    const long long per = in.integer("the nodes per tetrahedron (4 or 10)", 4, 10);
    if (per != 4 && per != 10) throw in.error("expected 4 or 10 nodes per tetrahedron");
    const long long attributes = in.integer("the region-attribute count", 0, 1 << 20);
    const long long count = (long long)m.positions.size();
    check_room(std::uint64_t(n), 2.0 * double(1 + per + attributes), in.remaining(), ele_path, "the tetrahedra");
    m.tets.resize(std::size_t(n));
    for (long long t = 0; t < n; ++t) {
      in.integer("the index of tetrahedron " + std::to_string(t), 0, kMaxMeshElements);
      for (long long k = 0; k < per; ++k) {
        const long long v =
            in.integer("a node of tetrahedron " + std::to_string(t), first_index, first_index + count - 1);
        if (k < 4) m.tets[std::size_t(t)][std::size_t(k)] = std::uint32_t(v - first_index);  // corner nodes only
      }
      for (long long a = 0; a < attributes; ++a) in.real("a region attribute");
    }
  }
  finish_tet_mesh(m, m.description);
  return m;
}

}  // namespace pvr
