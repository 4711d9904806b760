// The dissertation's tetrahedral-mesh format (.tet, Geomview-OFF-like): "TET",
// the vertex and tetrahedron counts, then x y z s per vertex and i j k l per
// tetrahedron; '#' comments.
#include "pvr/core/error.hpp"
#include "pvr/io/binary_data.hpp"
#include "pvr/io/text_tokens.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"

namespace pvr {

TetMesh read_tet_file(const std::string& path) {
  const auto bytes = read_file_bytes(path);
  TextTokens in(bytes, path, TextTokens::Places::Lines, true);
  if (in.expect("the magic word TET") != "TET") throw in.error("expected the magic word TET on the first line");
  TetMesh m;
  m.description = path;
  const long long nv = in.integer("the vertex count", 0, kMaxMeshElements),
                  nt = in.integer("the tetrahedron count", 0, kMaxMeshElements);
  // "x y z s" and "i j k l": at least 8 characters each.
  check_room(std::uint64_t(nv) + std::uint64_t(nt), 8.0, in.remaining(), path, "the vertices and tetrahedra");
  m.positions.resize(std::size_t(nv));
  m.scalars.resize(std::size_t(nv));
  for (long long i = 0; i < nv; ++i) {
    const std::string what = "vertex " + std::to_string(i);
    m.positions[std::size_t(i)] = {in.real(what + " x"), in.real(what + " y"), in.real(what + " z")};
    m.scalars[std::size_t(i)] = in.real(what + " scalar");
  }
  m.tets.resize(std::size_t(nt));
  for (long long t = 0; t < nt; ++t)
    for (int k = 0; k < 4; ++k) {
      m.tets[std::size_t(t)][std::size_t(k)] =
          std::uint32_t(in.integer("index " + std::to_string(k) + " of tetrahedron " + std::to_string(t), 0, nv - 1));
    }
  std::string extra;
  if (in.next(extra)) throw in.error("unexpected '" + extra + "' after the last tetrahedron");
  finish_tet_mesh(m, path);
  return m;
}

}  // namespace pvr
