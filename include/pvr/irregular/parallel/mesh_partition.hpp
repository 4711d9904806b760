#pragma once
// Cutting a tetrahedral mesh into sub-meshes for the MPI pipeline (section 5.3).
//
// Hierarchical cuts of the mesh's bounding box, each along the longest axis
// of its box, placed so the weight on each side is in proportion to the
// leaves there (any leaf count): the vertex count (Balance "vertices"), or the
// tetrahedra's estimated sweep work, each at its centroid (Balance "work",
// sweep_work_weights). A vertex exactly on a cut plane is on its upper side. Each tetrahedron goes to the leaf holding
// most of its vertices, ties to the lowest leaf number. So a sub-mesh's tetrahedra reach out of its box; the regions,
// not the sub-meshes, tile space, and stencils are clipped at the regions' planes (irregular/stencils.hpp).
//
// The cuts lie on a grid of kMeshCutGrid steps per axis over the box, so the
// BSP tree is the pipeline's integer BspTree over a virtual grid: dims
// kMeshCutGrid + 1, spacing box extent / kMeshCutGrid, centred on the box's
// centre like MeshCamera. Its leaves' `full` counts tetrahedra, `vertices` the
// vertices they use.
#include <cstdint>
#include <vector>

#include "pvr/core/bsp_tree.hpp"
#include "pvr/core/enum_names.hpp"
#include "pvr/irregular/mesh/tet_mesh.hpp"
#include "pvr/irregular/sweep/mesh_camera.hpp"
#include "pvr/irregular/sweep/mesh_render_settings.hpp"

namespace pvr {

enum class MeshBalance { Vertices, Work };
inline constexpr EnumNames<MeshBalance, 2> kMeshBalanceNames{
    "balance", {{{MeshBalance::Vertices, "vertices"}, {MeshBalance::Work, "work"}}}};

inline constexpr int kMeshCutGrid = 1 << 20;

// The BSP cut of a mesh's box with world-coordinate planes, relative to the
// box's centre (MeshCamera's coordinates): what the sub-meshes clip at.
struct RegionTree {
  struct Node {
    int axis = -1;     // -1: a leaf
    double plane = 0;  // along axis, relative to the centre
    int children[2] = {-1, -1};
    int leaf = -1;
  };
  std::vector<Node> nodes;  // nodes[0] the root
  int leaves = 0;

  // The regions the ray through screen point (px, py) crosses, front to back:
  // spans[i] = (leaf, w_end), leaf's stretch of the ray ending at screen depth
  // w_end (the last one's is +inf); the first begins at -inf.
  struct Span {
    int leaf;
    double w_end;
  };
  void along_ray(const MeshCamera& camera, double px, double py, std::vector<Span>& spans) const;
};

// Where partition_mesh puts a vertex (the leaf whose box holds it, a vertex on a
// plane above it) and a tetrahedron (the leaf holding most of its vertices, ties
// to the lowest): the same rule, in the same arithmetic, for a rank that reads
// its own tetrahedra from pieces of the mesh.
struct MeshLeafLocator {
  struct Node {
    int axis = -1;     // -1: a leaf
    double plane = 0;  // absolute, along axis
    int children[2] = {-1, -1};
    int leaf = -1;
  };
  std::vector<Node> nodes;

  int leaf_of(const glm::dvec3& p) const;
  int leaf_of_tet(const int vertex_leaves[4]) const;
  int leaf_of_tet(const std::array<glm::dvec3, 4>& corners) const;
};

struct MeshPartition {
  BspTree tree;
  MeshLeafLocator locator;
  glm::ivec3 dims{0};  // the virtual grid
  glm::dvec3 spacing{1.0};
  glm::dvec3 centre{0.0};  // of the mesh's box, where the grid is centred
  RegionTree regions;
  std::vector<std::vector<std::uint32_t>> leaf_tets;          // per leaf, ascending
  std::vector<std::pair<glm::dvec3, glm::dvec3>> leaf_boxes;  // per leaf, world coordinates (closed)
};

// Tetrahedron weights for Balance "work": each one's estimated sweep cost (a
// fixed cost for its events and activation, plus its projected area in
// pixels: the rays it integrates), averaged over `views` (the frames of the
// animation the partition serves). With SliceUpdate::Buckets a tetrahedron
// that no scanline cuts is never activated: it costs only its filing.
std::vector<double> sweep_work_weights(const TetMesh& mesh, const std::vector<MeshCamera>& views,
                                       SliceUpdate slices = SliceUpdate::Buckets);

// `tet_weights`: per tetrahedron (balancing them), or empty (balancing the
// vertex count). Throws InputError for fewer than one leaf.
MeshPartition partition_mesh(const TetMesh& mesh, int leaves, const std::vector<double>& tet_weights = {});

// The sub-mesh of `tets` (indices into mesh.tets): those tetrahedra with just
// the vertices and scalars they use, renumbered in ascending order; not finished
// (finish_tet_mesh builds its topology).
TetMesh extract_sub_mesh(const TetMesh& mesh, const std::vector<std::uint32_t>& tets);

// What a finished sub-mesh of `tets` tetrahedra and `vertices` vertices holds
// (TetMesh::bytes), at most: every vertex counted as external.
std::uint64_t predicted_mesh_bytes(std::uint64_t tets, std::uint64_t vertices);

}  // namespace pvr
