#pragma once
// The tetrahedral mesh as a pipeline Scene (Chapter 5): the data-reading rank
// cuts the mesh into sub-meshes (irregular/mesh_partition) and sends each
// rendering rank its own tetrahedra with just the vertices they use; the rank
// rebuilds their topology and sweeps them (the sweep-plane caster), emitting
// stencils clipped at the BSP planes (irregular/stencils) that it exchanges
// with the other ranks of its cluster; each rank composites its region's.
// A .pvtu is read in place: the data-reading rank reads every piece's points
// (the vertex balance needs them; it keeps only the positions), and each
// rendering rank reads the pieces whose points reach its region's box, keeping
// the tetrahedra partition_mesh's rule gives it.
#include <memory>
#include <string>
#include <vector>

#include "pvr/irregular/integration/segment_integration.hpp"
#include "pvr/irregular/mesh/mesh_source.hpp"
#include "pvr/irregular/mesh/tet_box_tree.hpp"
#include "pvr/irregular/mesh/tet_mesh.hpp"
#include "pvr/irregular/mesh/vtk_xml_mesh.hpp"
#include "pvr/irregular/parallel/mesh_partition.hpp"
#include "pvr/irregular/sweep/mesh_render_settings.hpp"
#include "pvr/pipeline/scene.hpp"

namespace pvr {

// What a mesh scene reads and how it renders and cuts it.
struct MeshSceneSettings {
  MeshSource source;  // a PLOT3D grid's Q file, quantity and stride
  MeshRenderSettings render;
  MeshBalance balance = MeshBalance::Vertices;
};

// The knobs, in their wire order: the source's (q, field, stride), the
// casters' (mesh_knobs), then balance.
const KnobTable<MeshSceneSettings>& mesh_scene_knobs();

class MeshScene : public Scene {
 public:
  static constexpr const char* kKind = "mesh";

  // `mesh`: already read (finished), or null to read the job's on partition().
  explicit MeshScene(const MeshSceneSettings& settings, std::shared_ptr<const TetMesh> mesh = nullptr);
  static std::unique_ptr<Scene> decode(ByteReader& r);

  void validate() const override;
  std::string kind() const override { return kKind; }
  void encode(ByteWriter& w) const override { mesh_scene_knobs().encode(w, settings_); }
  nlohmann::json settings_stats() const override { return mesh_scene_knobs().stats(settings_); }
  ScenePartition partition(const FrameJob& job, const TransferFunction& tf, const std::vector<int>& leaves,
                           const PipelineOptions& options) override;
  // A step with the partitioned mesh's cells and points: its sub-meshes' scalars only.
  bool load_step(const FrameJob& job, const TransferFunction& tf, const ScenePartition& p,
                 const std::vector<int>& leaves, const PipelineOptions& options) override;
  std::vector<std::uint8_t> leaf_payload(const ScenePartition& p, int cluster, int leaf) const override;
  void release_data() override;
  std::unique_ptr<LeafRenderer> make_leaf(const std::vector<std::uint8_t>& payload, const TransferFunction& tf,
                                          const LeafRenderer* previous = nullptr) const override;
  std::uint64_t leaf_bytes(const BspTree& tree, int leaf) const override;
  bool exchanges_fragments() const override { return true; }
  nlohmann::json data_reads() const override { return reads_; }

 private:
  ScenePartition partition_pieces(const FrameJob& job, const std::vector<int>& leaves);

  MeshSceneSettings settings_;
  std::shared_ptr<const VtkMeshIndex> pieces_;                  // a .pvtu read in place
  std::vector<std::pair<glm::dvec3, glm::dvec3>> piece_boxes_;  // each piece's points' box
  nlohmann::json reads_;
  std::shared_ptr<const TetMesh> mesh_;
  std::vector<MeshPartition> partitions_;      // per rendering cluster, on the data-reading rank
  bool series_ = false;                        // a time series: the partitions outlive a step's mesh
  bool scalars_only_ = false;                  // a step of the partitioned mesh: leaves get their scalars
  double unit_length_ = 0, table_length_ = 1;  // the whole mesh's, for every sub-mesh
};

// What a rank that read its sub-mesh in place read, and the region's box that chose the pieces.
struct InPlaceReads {
  PieceReads pieces;
  std::pair<glm::dvec3, glm::dvec3> box;
};

// A rendering rank's sub-mesh, rendered as stencils for every region of its cluster.
class MeshLeaf : public LeafRenderer {
 public:
  MeshLeaf(TetMesh sub_mesh, int leaf, RegionTree regions, glm::dvec3 centre, const TransferFunction& tf,
           const MeshRenderSettings& settings, double table_length, InPlaceReads reads = {});
  // This leaf for a step of the same mesh with other scalars (one a vertex, in this sub-mesh's order).
  std::unique_ptr<MeshLeaf> with_scalars(std::vector<double> scalars) const;
  int leaf() const { return leaf_; }
  std::size_t vertices() const { return mesh_.positions.size(); }
  PixelRect footprint(const Camera& camera) const override;
  Image render(const Camera& camera, PixelRect rect, LeafFrameStats& stats) const override;
  std::uint64_t data_bytes() const override { return mesh_.bytes(); }
  std::uint64_t acceleration_bytes() const override;
  nlohmann::json describe() const override;

  bool exchanges_fragments() const override { return true; }
  std::vector<std::vector<std::uint8_t>> render_fragments(const Camera& camera, PixelRect band, PixelRect rows,
                                                          FragmentRouting routing,
                                                          LeafFrameStats& stats) const override;
  SubImage merge_fragments(const std::vector<std::vector<std::uint8_t>>& parts, PixelRect rows,
                           LeafFrameStats& stats) const override;

 private:
  TetMesh mesh_;
  InPlaceReads reads_;  // if it read its tetrahedra in place
  int leaf_;
  RegionTree regions_;
  glm::dvec3 centre_;
  TransferFunction tf_;
  MeshRenderSettings settings_;  // unit_length: the whole mesh's
  double table_length_;
  SegmentIntegrator integrate_;
  std::unique_ptr<TetBoxTree> box_tree_;  // lock-step only
};

}  // namespace pvr
