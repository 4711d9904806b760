#pragma once
// Ray casting of a regular volume (section 2.4) with the emission-absorption
// model of section 2.3, optional PARC presence acceleration, early ray
// termination and Phong shading. OpenMP threads share the image by tiles.
//
// Samples sit at t = (i + 1/2) * step along each ray, measured from the ray's
// origin (the eye, or the image plane for orthographic views). The lattice does
// not depend on which parts of the volume are skipped, so PARC, naive and
// sub-volume renders all take the same samples where they take any.
#include <functional>
#include <memory>
#include <optional>

#include "pvr/core/camera.hpp"
#include "pvr/core/image.hpp"
#include "pvr/core/transfer_function.hpp"
#include "pvr/core/transfer_table.hpp"
#include "pvr/core/volume.hpp"
#include "pvr/regular/preintegrated_table.hpp"
#include "pvr/regular/supervoxel_grid.hpp"
#include "pvr/regular/volume_render_settings.hpp"
#include "pvr/regular/voxel_quantization.hpp"

namespace pvr {

using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

// The part of a larger volume a caster holds (a BSP leaf on a rendering rank):
// its voxels are global voxels offset.., and it samples only the region
// [region_lo, region_hi] of global voxel coordinates. A sample on a face shared
// with a neighbouring region belongs to exactly one of them: along each ray the
// region is the parameter interval [t_enter, t_exit), computed in global
// coordinates so that neighbours agree to the bit.
struct VolumeBlock {
  glm::ivec3 global_dims{0};
  glm::ivec3 offset{0};
  glm::ivec3 region_lo{0}, region_hi{0};

  static VolumeBlock whole(glm::ivec3 dims) { return {dims, glm::ivec3(0), glm::ivec3(0), dims - 1}; }
  // The block of voxels a region needs: the region plus one ghost voxel on
  // each side (trilinear reads +1, gradients -1 and +2), clipped to the volume.
  static VolumeBlock for_region(glm::ivec3 global_dims, glm::ivec3 region_lo, glm::ivec3 region_hi);
  glm::ivec3 block_dims() const;  // for_region's block size
};

// Copies a block's voxels out of the whole volume.
Volume extract_block(const Volume& whole, const VolumeBlock& block);

class RayCaster {
 public:
  // Work and index limits, refused with a message rather than run: samples one ray
  // may take (a 4096^3 volume's diagonal at a 1/1000-voxel step), and the largest
  // sample index along a ray (well inside a long, and exact in a double).
  static constexpr long kMaxSamplesPerRay = 1L << 23;
  static constexpr double kMaxSampleIndex = 1e15;

  // Keeps references to volume and transfer function: they must outlive the caster.
  // `volume` is the whole volume, or the block's voxels when `block` is given.
  RayCaster(const Volume& volume, const TransferFunction& tf, const VolumeRenderSettings& settings,
            std::optional<VolumeBlock> block = std::nullopt);
  RayCaster(const RayCaster&) = delete;  // it may refer to its own 16-bit copy
  RayCaster& operator=(const RayCaster&) = delete;

  // A camera framing the whole volume.
  Camera camera(const CameraSpec& spec, int width, int height) const;
  // The whole image.
  Image render(const Camera& camera, VolumeFrameStats* stats = nullptr, const ProgressCallback& progress = {}) const;
  // Only the pixels of `rect`: an image of rect's size.
  Image render_rect(const Camera& camera, PixelRect rect, VolumeFrameStats* stats = nullptr,
                    const ProgressCallback& progress = {}) const;
  // The pixels the sampled region can cover (its projected box, a pixel of margin).
  PixelRect footprint(const Camera& camera) const;

  const VolumeRenderSettings& settings() const { return settings_; }  // effective settings
  const SupervoxelGrid& supervoxels() const { return grid_; }
  double bounding_radius() const;
  std::size_t bytes() const;  // what the caster holds beyond the volume (a 16-bit copy included)

 private:
  // Throws InputError when the view puts sample indices beyond kMaxSampleIndex.
  void check_sample_indices(const Camera& camera) const;
  // The largest sample index a ray of this view can reach.
  double last_sample_index(const Camera& camera) const;

  template <class Real, class Voxel, class Classifier, Shading kShading, bool kPresence>
  void render_tiles(const Camera& camera, PixelRect rect, const Classifier& classify, Image& image,
                    VolumeFrameStats& stats, const ProgressCallback& progress) const;
  void dispatch_render(const Camera& camera, PixelRect rect, Image& image, VolumeFrameStats& stats,
                       const ProgressCallback& progress) const;

  // --voxels u16: the copy sampled and the transfer function in its units
  // (first: the references below point at them where they are there).
  std::optional<QuantizedVolume> quantized_;
  std::optional<TransferFunction> quantized_tf_;
  const Volume& volume_;
  VolumeBlock block_;
  const TransferFunction& tf_;
  VolumeRenderSettings settings_;
  TransferTable table_;  // classifies supervoxels in every mode, samples in post-classification
  std::optional<PreintegratedTable> preintegrated_;  // built only for pre-integrated classification
  SupervoxelGrid grid_;
  // What the packets' beams walk (ray_beams.hpp): supervoxels of beam_k_ voxels
  // (grid_'s or half theirs), dilated by one.
  int beam_k_ = 0;
  std::optional<SupervoxelGrid> beam_grid_;
};

}  // namespace pvr
