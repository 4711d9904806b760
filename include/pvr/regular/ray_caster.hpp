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

#include "pvr/core/camera.hpp"
#include "pvr/core/image.hpp"
#include "pvr/core/transfer_function.hpp"
#include "pvr/core/transfer_table.hpp"
#include "pvr/core/volume.hpp"
#include "pvr/regular/render_settings.hpp"
#include "pvr/regular/supervoxel_grid.hpp"

namespace pvr {

using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

class RayCaster {
 public:
  // Keeps references to volume and transfer function: they must outlive the caster.
  RayCaster(const Volume& volume, const TransferFunction& tf, const RenderSettings& settings);

  // A camera framing this volume.
  Camera camera(const CameraSpec& spec, int width, int height) const;
  Image render(const Camera& camera, FrameStats* stats = nullptr, const ProgressCallback& progress = {}) const;

  const RenderSettings& settings() const { return settings_; }  // effective settings
  const SupervoxelGrid& supervoxels() const { return grid_; }
  double bounding_radius() const;
  std::size_t bytes() const;  // what the caster holds beyond the volume

 private:
  void dispatch_render(const Camera& camera, Image& image, FrameStats& stats, const ProgressCallback& progress) const;
  template <class Real, class Classifier, Shading kShading, bool kPresence>
  void render_tiles(const Camera& camera, const Classifier& classify, Image& image, FrameStats& stats,
                    const ProgressCallback& progress) const;

  const Volume& volume_;
  const TransferFunction& tf_;
  RenderSettings settings_;
  TransferTable table_;
  SupervoxelGrid grid_;
};

}  // namespace pvr
