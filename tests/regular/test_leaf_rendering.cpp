// A volume rendered as BSP leaves and composited in view order equals the
// single render: the foundation of the MPI pipeline, tested without MPI.
#include <gtest/gtest.h>

#include "pvr/core/sub_image.hpp"
#include "pvr/core/transfer_table.hpp"
#include "pvr/core/view_order.hpp"
#include "pvr/io/image_io.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/regular/partition.hpp"
#include "pvr/regular/ray_caster.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

std::vector<CameraSpec> views(Projection projection) {
  std::vector<CameraSpec> out;
  const std::pair<glm::dvec3, double> r[] = {{{0, 1, 0}, 0},   {{0, 1, 0}, 90},  {{0, 1, 0}, 180}, {{0, 1, 0}, 270},
                                             {{1, 0, 0}, 90},  {{1, 0, 0}, -90}, {{1, 1, 0}, 45},  {{1, 2, 3}, 130},
                                             {{0, 1, 1}, 200}, {{3, 1, 0}, 300}};
  for (auto [axis, angle] : r) {
    CameraSpec s;
    s.projection = projection;
    s.rotation_axis = axis;
    s.rotation_degrees = angle;
    out.push_back(s);
  }
  return out;
}

Image render_by_leaves(const Volume& v, const TransferFunction& tf, const VolumeRenderSettings& settings,
                       const BspTree& tree, const Camera& camera) {
  std::vector<SubImage> parts(tree.leaves.size());
  std::vector<Volume> blocks;
  for (std::size_t l = 0; l < tree.leaves.size(); ++l) {
    const VolumeBlock block = VolumeBlock::for_region(v.dims, tree.voxel_lo(int(l)), tree.voxel_hi(int(l)));
    const Volume data = extract_block(v, block);
    const RayCaster caster(data, tf, settings, block);
    const PixelRect rect = caster.footprint(camera);
    parts[l] = {rect, caster.render_rect(camera, rect)};
  }
  SubImage result;
  for (int leaf : leaves_front_to_back(tree, camera, v.spacing)) {
    result = result.rect.empty() && result.pixels.width() == 0 ? parts[std::size_t(leaf)]
                                                               : composite_over(result, parts[std::size_t(leaf)]);
  }
  Image full(camera.width(), camera.height());
  paste(result, full);
  return full;
}

TEST(LeafRendering, CompositedLeavesEqualTheSingleRender) {
  const Volume v = read_volume(test::shared_data("volumes/neghip.slc"));
  const TransferFunction tf = TransferFunction::read_file(std::string(PVR_SOURCE_DIR) + "/data/tf/neghip.tf");
  VolumeRenderSettings settings;
  settings.shading = Shading::Phong;
  // Default settings: early termination at 0.995 is per leaf here and per ray in
  // the single render; the difference is at most 1 - 0.995 of the intensity.
  const TransferTable table(tf, settings.step, settings.exponential);
  SupervoxelGrid balance(v, 2);
  balance.classify([&](float lo, float hi) { return table.opacity_nonzero_in(lo, hi); });
  const RayCaster whole(v, tf, settings);
  for (int leaves : {2, 5, 8}) {
    const BspTree tree = build_bsp(balance, leaves, VolumeBalance::Content);
    for (Projection p : {Projection::Orthographic, Projection::Perspective}) {
      for (const CameraSpec& view : views(p)) {
        const Camera camera = whole.camera(view, 96, 80);
        const ImageDifference d = compare_rgb8(render_by_leaves(v, tf, settings, tree, camera), whole.render(camera));
        EXPECT_LE(d.max_abs, 2.0 / 255 + 1e-9) << leaves << " leaves, angle " << view.rotation_degrees
                                               << (p == Projection::Perspective ? " perspective" : "");
      }
    }
  }
}

}  // namespace
}  // namespace pvr
