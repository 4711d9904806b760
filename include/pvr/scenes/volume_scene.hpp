#pragma once
// The regular grid as a pipeline Scene: content-balanced BSP leaves of the
// volume (section 3.2), each rendered by a PARC ray caster over its block of
// voxels (section 3.3's rendering clusters). A .pvti is read in place: the
// data-reading rank reads its index (and, for the content balance, streams the
// pieces one at a time into the supervoxel grid); each rendering rank reads
// the pieces overlapping its block and no other.
#include <memory>

#include "pvr/core/volume.hpp"
#include "pvr/io/vtk_xml_image.hpp"
#include "pvr/pipeline/scene.hpp"
#include "pvr/regular/partition.hpp"
#include "pvr/regular/ray_caster.hpp"
#include "pvr/regular/supervoxel_grid.hpp"
#include "pvr/regular/volume_render_settings.hpp"

namespace pvr {

// How a volume scene renders, and how it is cut into leaves (section 3.2).
struct VolumeSceneSettings {
  VolumeRenderSettings render;
  VolumePartitioning partitioning;
};

// The knobs, in their wire order: the caster's (volume_knobs), then the
// partitioning's (balance, balance-supervoxel).
const KnobTable<VolumeSceneSettings>& volume_scene_knobs();

class VolumeScene : public Scene {
 public:
  static constexpr const char* kKind = "volume";

  // `volume`: the dataset already read, or null to read the job's on partition().
  explicit VolumeScene(const VolumeSceneSettings& settings, std::shared_ptr<const Volume> volume = nullptr);
  static std::unique_ptr<Scene> decode(ByteReader& r);

  void validate() const override { volume_scene_knobs().check(settings_), settings_.render.validate(); }
  std::string kind() const override { return kKind; }
  void encode(ByteWriter& w) const override { volume_scene_knobs().encode(w, settings_); }
  nlohmann::json settings_stats() const override { return volume_scene_knobs().stats(settings_); }
  ScenePartition partition(const FrameJob& job, const TransferFunction& tf, const std::vector<int>& leaves,
                           const PipelineOptions& options) override;
  bool load_step(const FrameJob& job, const TransferFunction& tf, const ScenePartition& p,
                 const std::vector<int>& leaves, const PipelineOptions& options) override;
  std::vector<std::uint8_t> leaf_payload(const ScenePartition& p, int cluster, int leaf) const override;
  void release_data() override { volume_.reset(); }
  std::unique_ptr<LeafRenderer> make_leaf(const std::vector<std::uint8_t>& payload, const TransferFunction& tf,
                                          const LeafRenderer* previous = nullptr) const override;
  std::uint64_t leaf_bytes(const BspTree& tree, int leaf) const override;
  nlohmann::json data_reads() const override { return reads_; }

 private:
  SupervoxelGrid pieces_grid(const VtkImageIndex& index, int k, bool content);

  VolumeSceneSettings settings_;
  std::shared_ptr<const Volume> volume_;
  std::size_t bytes_per_voxel_ = sizeof(float);  // of the data partitioned: leaf_bytes after release_data()
  std::shared_ptr<const VtkImageIndex> pieces_;  // a .pvti read in place
  nlohmann::json reads_;
};

// A rendering rank's sub-volume: its block of voxels (the region plus ghost
// voxels) and the caster over it, sampling in the whole volume's coordinates.
class VolumeLeaf : public LeafRenderer {
 public:
  VolumeLeaf(Volume block_data, const VolumeBlock& block, const TransferFunction& tf,
             const VolumeRenderSettings& settings, PieceReads reads = {});
  PixelRect footprint(const Camera& camera) const override { return caster_->footprint(camera); }
  Image render(const Camera& camera, PixelRect rect, LeafFrameStats& stats) const override;
  std::uint64_t data_bytes() const override { return data_.bytes(); }
  std::uint64_t acceleration_bytes() const override { return caster_->bytes(); }
  nlohmann::json describe() const override;

 private:
  PieceReads reads_;  // the pieces it read in place, if it did
  VolumeBlock block_;
  Volume data_;
  TransferFunction tf_;  // the caster keeps a reference
  std::unique_ptr<RayCaster> caster_;
};

}  // namespace pvr
