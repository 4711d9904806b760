#pragma once
// An unstructured tetrahedral mesh (issue 5): vertex positions and scalars,
// tetrahedra as four vertex indices, and the topology recovered on load — the
// neighbour across each face (found by hashing faces), external faces and
// vertices, connected components. Tetrahedra are stored positively oriented
// (det[b-a, c-a, d-a] > 0); face k of a tetrahedron is the one opposite its
// vertex k.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace pvr {

struct TetMesh {
  std::vector<glm::dvec3> positions;
  std::vector<double> scalars;
  std::vector<std::array<std::uint32_t, 4>> tets;
  std::string description;

  // Filled by finish_tet_mesh():
  std::vector<std::array<std::int32_t, 4>> neighbours;  // across face k, -1 on the boundary
  // The vertices on an external face (the sweep's seeds), and a tetrahedron
  // incident to each: where the walk around it (vertex_star.hpp) starts.
  std::vector<std::uint32_t> external_vertices, external_vertex_tets;
  // (vertex, tetrahedron) for every fan of a pinched vertex, sorted: incident
  // tetrahedra are walked, not stored (16 bytes a tetrahedron).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pinched_fans;
  std::size_t external_faces = 0, components = 0, repaired_orientations = 0;
  std::size_t dropped_tets = 0;  // set by readers: zero-volume pieces of collapsed cells left out
  glm::dvec3 lo{0}, hi{0};       // bounding box
  double scalar_min = 0, scalar_max = 0;

  std::size_t bytes() const;  // what the mesh holds, all arrays together
  double bytes_per_tet() const { return tets.empty() ? 0.0 : double(bytes()) / double(tets.size()); }
};

// Checks and completes a mesh read from `file`: every index in range, every
// position and scalar finite, no tetrahedron of zero volume (|6V| <= 1e-14 L^3,
// L its longest edge) — each an InputError naming the tetrahedron; inverted
// tetrahedra are repaired by swapping two vertices (counted in
// repaired_orientations, for a warning); then the topology. A face shared by
// more than two tetrahedra, or by two on the same side of it, is an InputError.
void finish_tet_mesh(TetMesh& mesh, const std::string& file);

// What a time series' steps share when only their scalars change: the counts
// and a hash of the connectivity and the positions. Equal keys are taken as the
// same mesh (a 64-bit hash: a false match is a 1 in 2^64 chance).
struct MeshTopologyKey {
  std::uint64_t vertices = 0, tets = 0, hash = 0;
  bool operator==(const MeshTopologyKey&) const = default;
};
MeshTopologyKey topology_key(const TetMesh& mesh);

}  // namespace pvr
