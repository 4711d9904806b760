#include "pvr/scenes/volume_scene.hpp"

#include <cstdio>

#include "pvr/core/error.hpp"
#include "pvr/core/transfer_table.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/regular/partition.hpp"

namespace pvr {
namespace {

double mib(std::uint64_t bytes) { return double(bytes) / (1024.0 * 1024.0); }

std::uint64_t largest_leaf(const BspTree& tree) {
  std::uint64_t most = 0;
  for (int l = 0; l < int(tree.leaves.size()); ++l) most = std::max(most, leaf_bytes(tree, l));
  return most;
}

// The requested partition, or the equal-volume one when the requested one puts
// more on a rank than the memory cap allows; refuses when neither fits.
BspTree feasible_partition(const SupervoxelGrid& grid, int leaves, const PipelineOptions& options) {
  BspTree tree = build_bsp(grid, leaves, options.balance);
  const std::uint64_t cap = options.memory_cap_bytes;
  if (cap == 0 || largest_leaf(tree) <= cap) return tree;
  const std::uint64_t wanted = largest_leaf(tree);
  if (options.balance == Balance::Content) {
    BspTree naive = build_bsp(grid, leaves, Balance::Naive);
    if (largest_leaf(naive) <= cap) {
      std::fprintf(stderr,
                   "pvr: the content-based partition needs %.1f MiB on one rendering rank, over the %.1f MiB cap; "
                   "using the equal-volume partition instead (%.1f MiB, full-supervoxel max/min %.2f)\n",
                   mib(wanted), mib(cap), mib(largest_leaf(naive)), naive.imbalance());
      return naive;
    }
  }
  throw InputError("no partition into " + std::to_string(leaves) + " leaves fits the memory cap of " +
                   std::to_string(mib(cap)) + " MiB per rendering rank (the largest leaf needs " +
                   std::to_string(mib(wanted)) + " MiB): use more rendering ranks or raise --memory-cap");
}

}  // namespace

VolumeScene::VolumeScene(const RenderSettings& settings, std::shared_ptr<const Volume> volume)
    : settings_(settings), volume_(std::move(volume)) {}

void VolumeScene::encode(ByteWriter& w) const {
  const RenderSettings& s = settings_;
  w.put(s.step).put<std::uint8_t>(s.presence).put<std::int32_t>(s.supervoxel).put<std::int32_t>(int(s.exponential));
  w.put(s.ert).put<std::int32_t>(int(s.shading)).put<std::uint8_t>(s.reference);
}

std::unique_ptr<Scene> VolumeScene::decode(ByteReader& r) {
  RenderSettings s;
  s.step = r.get<double>();
  s.presence = r.get<std::uint8_t>();
  s.supervoxel = r.get<std::int32_t>();
  s.exponential = ExponentialModel(r.get<std::int32_t>());
  s.ert = r.get<double>();
  s.shading = Shading(r.get<std::int32_t>());
  s.reference = r.get<std::uint8_t>();
  return std::make_unique<VolumeScene>(s);
}

ScenePartition VolumeScene::partition(const FrameJob& job, const TransferFunction& tf, const std::vector<int>& leaves,
                                      const PipelineOptions& options) {
  if (!volume_) volume_ = std::make_shared<const Volume>(read_volume(job.dataset));
  const Volume& volume = *volume_;
  // Balanced on what the casters will find full: the same table they classify with.
  const RenderSettings& s = settings_;
  const TransferTable table(tf, s.reference ? std::min(s.step, 1.0 / 16) : s.step, s.exponential);
  SupervoxelGrid grid(volume, options.balance_supervoxel);
  grid.classify([&](float lo, float hi) { return table.opacity_nonzero_in(lo, hi); });
  ScenePartition p{volume.dims, volume.spacing, glm::dvec3(0.0), {}};
  for (int n : leaves) p.trees.push_back(feasible_partition(grid, n, options));
  return p;
}

std::vector<std::uint8_t> VolumeScene::leaf_payload(const ScenePartition& p, int cluster, int leaf) const {
  PVR_CHECK(volume_, "volume scene: a leaf asked for before the data was read");
  const BspTree& tree = p.trees[std::size_t(cluster)];
  const VolumeBlock block = VolumeBlock::for_region(volume_->dims, tree.voxel_lo(leaf), tree.voxel_hi(leaf));
  const Volume data = extract_block(*volume_, block);
  ByteWriter w;
  w.put(block).put(volume_->spacing);
  w.put_bytes(data.values.data(), data.values.size() * sizeof(float));
  return std::move(w.bytes());
}

std::unique_ptr<LeafRenderer> VolumeScene::make_leaf(const std::vector<std::uint8_t>& payload,
                                                     const TransferFunction& tf) const {
  ByteReader r(payload);
  const auto block = r.get<VolumeBlock>();
  Volume data;
  allocate_volume(data, block.block_dims(), "block");
  data.spacing = r.get<glm::dvec3>();
  if (r.remaining() != data.values.size() * sizeof(float)) throw Error("block message has the wrong size");
  r.get_bytes(data.values.data(), data.values.size() * sizeof(float));
  data.update_range();
  return std::make_unique<VolumeLeaf>(std::move(data), block, tf, settings_);
}

std::uint64_t VolumeScene::leaf_bytes(const BspTree& tree, int leaf) const { return pvr::leaf_bytes(tree, leaf); }

VolumeLeaf::VolumeLeaf(Volume block_data, const VolumeBlock& block, const TransferFunction& tf,
                       const RenderSettings& settings)
    : data_(std::move(block_data)), tf_(tf), caster_(std::make_unique<RayCaster>(data_, tf_, settings, block)) {}

Image VolumeLeaf::render(const Camera& camera, PixelRect rect, LeafFrameStats& stats) const {
  FrameStats s;
  Image image = caster_->render_rect(camera, rect, &s);
  stats = {s.wall_seconds, s.cpu_seconds, s.samples};
  return image;
}

}  // namespace pvr
