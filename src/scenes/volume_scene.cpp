#include "pvr/scenes/volume_scene.hpp"

#include <cstdio>
#include <optional>

#include "pvr/core/error.hpp"
#include "pvr/core/transfer_table.hpp"
#include "pvr/io/time_series.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/regular/partition.hpp"

namespace pvr {
namespace {

double mib(std::uint64_t bytes) { return double(bytes) / (1024.0 * 1024.0); }

std::string dims_text(glm::ivec3 d) {
  return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
}

std::uint64_t dims_key(glm::ivec3 d) {
  return (std::uint64_t(std::uint32_t(d.x)) << 42) ^ (std::uint64_t(std::uint32_t(d.y)) << 21) ^ std::uint32_t(d.z);
}

std::uint64_t largest_leaf(const BspTree& tree, std::size_t bytes_per_voxel) {
  std::uint64_t most = 0;
  for (int l = 0; l < int(tree.leaves.size()); ++l) most = std::max(most, leaf_bytes(tree, l, bytes_per_voxel));
  return most;
}

// The requested partition, or the equal-volume one when the requested one puts
// more on a rank than the memory cap allows; refuses when neither fits.
BspTree feasible_partition(const SupervoxelGrid& grid, int leaves, VolumeBalance balance,
                           const PipelineOptions& options, std::size_t bytes_per_voxel) {
  BspTree tree = build_bsp(grid, leaves, balance);
  const std::uint64_t cap = options.memory_cap_bytes;
  if (cap == 0 || largest_leaf(tree, bytes_per_voxel) <= cap) return tree;
  const std::uint64_t wanted = largest_leaf(tree, bytes_per_voxel);
  if (balance == VolumeBalance::Content) {
    BspTree naive = build_bsp(grid, leaves, VolumeBalance::Naive);
    if (largest_leaf(naive, bytes_per_voxel) <= cap) {
      std::fprintf(stderr,
                   "pvr: the content-based partition needs %.1f MiB on one rendering rank, over the %.1f MiB cap; "
                   "using the equal-volume partition instead (%.1f MiB, full-supervoxel max/min %.2f)\n",
                   mib(wanted), mib(cap), mib(largest_leaf(naive, bytes_per_voxel)), naive.imbalance());
      return naive;
    }
  }
  throw InputError("no partition into " + std::to_string(leaves) + " leaves fits the memory cap of " +
                   std::to_string(mib(cap)) + " MiB per rendering rank (the largest leaf needs " +
                   std::to_string(mib(wanted)) + " MiB): use more rendering ranks or raise --memory-cap");
}

}  // namespace

const KnobTable<VolumeSceneSettings>& volume_scene_knobs() {
  using S = VolumeSceneSettings;
  static const KnobTable<S> table = [] {
    KnobTable<S> t;
    t.lift(volume_knobs(), &S::render);
    t.lift(volume_partitioning_knobs(), &S::partitioning);
    return t;
  }();
  return table;
}

VolumeScene::VolumeScene(const VolumeSceneSettings& settings, std::shared_ptr<const Volume> volume)
    : settings_(settings), volume_(std::move(volume)) {}

std::unique_ptr<Scene> VolumeScene::decode(ByteReader& r) {
  VolumeSceneSettings s;
  volume_scene_knobs().decode(r, s);
  return std::make_unique<VolumeScene>(s);
}

// The supervoxel grid of a .pvti: for the content balance, each piece read in
// turn and dropped (one piece in memory at a time); for the equal-volume one, no data.
SupervoxelGrid VolumeScene::pieces_grid(const VtkImageIndex& index, int k, bool content) {
  SupervoxelGrid grid(index.dims(), k);
  PieceReads reads;
  if (content) {
    for (std::size_t i = 0; i < index.pieces.size(); ++i) {
      glm::ivec3 lo, hi;
      index.piece_box(index.pieces[i], lo, hi);
      grid.add_block(read_vtk_image_block(index, lo, hi, &reads, int(i)), lo);
    }
  }
  reads_ = {{"index", index.path},
            {"pieces_read", reads.files},
            {"bytes_read", reads.bytes},
            {"why", content ? "the content balance needs every piece's supervoxel ranges"
                            : "the equal-volume balance needs the index alone"}};
  return grid;
}

ScenePartition VolumeScene::partition(const FrameJob& job, const TransferFunction& tf, const std::vector<int>& leaves,
                                      const PipelineOptions& options) {
  // Balanced on what the casters will find full: the same table they classify with.
  const VolumeRenderSettings& s = settings_.render;
  const TransferTable table(tf, s.reference ? reference_step(s.step) : s.step, s.exponential);
  std::optional<SupervoxelGrid> grid;
  ScenePartition p;
  if (!volume_ && is_vtk_piece_index(job.dataset)) {
    pieces_ = std::make_shared<const VtkImageIndex>(read_vtk_image_index(job.dataset, job.array));
    grid.emplace(pieces_grid(*pieces_, settings_.partitioning.supervoxel,
                             settings_.partitioning.balance == VolumeBalance::Content));
    p = {pieces_->dims(), pieces_->world_spacing(), glm::dvec3(0.0), {}};
    Volume geometry;  // the checks a whole read makes, on the index's numbers
    geometry.dims = p.dims, geometry.spacing = p.spacing;
    check_volume_geometry(geometry, job.dataset);
  } else {
    if (!volume_) volume_ = std::make_shared<const Volume>(read_job_volume(job.dataset, job.time, job.array));
    grid.emplace(*volume_, settings_.partitioning.supervoxel);
    p = {volume_->dims, volume_->spacing, glm::dvec3(0.0), {}};
  }
  grid->classify([&](float lo, float hi) { return table.opacity_nonzero_in(lo, hi); });
  bytes_per_voxel_ = volume_ ? volume_->bytes_per_voxel() : sizeof(float);  // pieces: read as floats
  // --voxels u16: a rank holds its float block and the block's 16-bit copy.
  if (settings_.render.voxels == VoxelPrecision::UInt16 && bytes_per_voxel_ == sizeof(float)) bytes_per_voxel_ += 2;
  for (int n : leaves)
    p.trees.push_back(feasible_partition(*grid, n, settings_.partitioning.balance, options, bytes_per_voxel_));
  p.data_key = dims_key(p.dims);
  return p;
}

bool VolumeScene::load_step(const FrameJob& job, const TransferFunction&, const ScenePartition& p,
                            const std::vector<int>&, const PipelineOptions&) {
  const TimeStep step = selected_step(job.dataset, job.time);
  auto next = std::make_shared<const Volume>(read_volume_step(step, job.array));
  if (next->dims != p.dims) {
    throw input_error(step.describe(), "a step of " + job.dataset + " has " + dims_text(next->dims) +
                                           " voxels where the steps before have " + dims_text(p.dims) +
                                           ": every step must have the same dims");
  }
  volume_ = std::move(next);
  pieces_.reset();
  return true;
}

std::vector<std::uint8_t> VolumeScene::leaf_payload(const ScenePartition& p, int cluster, int leaf) const {
  PVR_CHECK(volume_ || pieces_, "volume scene: a leaf asked for before the data was read");
  const BspTree& tree = p.trees[std::size_t(cluster)];
  const VolumeBlock block = VolumeBlock::for_region(p.dims, tree.voxel_lo(leaf), tree.voxel_hi(leaf));
  ByteWriter w;
  if (pieces_) {
    // Read in place: the rank is told where, not sent the voxels.
    w.put<std::uint8_t>(1).put(block).put_string(pieces_->path).put_string(pieces_->array);
    return std::move(w.bytes());
  }
  const Volume data = extract_block(*volume_, block);
  w.put<std::uint8_t>(0).put(block).put(volume_->spacing).put<std::uint8_t>(std::uint8_t(data.type));
  data.visit([&](const auto* voxels) { w.put_bytes(voxels, data.bytes()); });
  return std::move(w.bytes());
}

std::unique_ptr<LeafRenderer> VolumeScene::make_leaf(const std::vector<std::uint8_t>& payload,
                                                     const TransferFunction& tf, const LeafRenderer*) const {
  ByteReader r(payload);
  const bool in_place = r.get<std::uint8_t>() != 0;
  const auto block = r.get<VolumeBlock>();
  if (in_place) {
    const std::string path = r.get_string(), array = r.get_string();
    const VtkImageIndex index = read_vtk_image_index(path, array);
    if (index.dims() != block.global_dims) throw InputError(path + ": the index changed while the job ran");
    PieceReads reads;
    Volume data = read_vtk_image_block(index, block.offset, block.offset + block.block_dims() - 1, &reads);
    return std::make_unique<VolumeLeaf>(std::move(data), block, tf, settings_.render, std::move(reads));
  }
  Volume data;
  data.spacing = r.get<glm::dvec3>();
  const auto type = VoxelType(r.get<std::uint8_t>());
  if (type != VoxelType::Float32 && type != VoxelType::UInt8 && type != VoxelType::UInt16)
    throw Error("block message has an unknown voxel type");
  allocate_volume(data, block.block_dims(), "block", type);
  if (r.remaining() != data.bytes()) throw Error("block message has the wrong size");
  data.visit([&](auto* voxels) { r.get_bytes(voxels, data.bytes()); });
  data.update_range();
  return std::make_unique<VolumeLeaf>(std::move(data), block, tf, settings_.render);
}

std::uint64_t VolumeScene::leaf_bytes(const BspTree& tree, int leaf) const {
  return pvr::leaf_bytes(tree, leaf, bytes_per_voxel_);
}

VolumeLeaf::VolumeLeaf(Volume block_data, const VolumeBlock& block, const TransferFunction& tf,
                       const VolumeRenderSettings& settings, PieceReads reads)
    : reads_(std::move(reads)),
      block_(block),
      data_(std::move(block_data)),
      tf_(tf),
      caster_(std::make_unique<RayCaster>(data_, tf_, settings, block)) {}

nlohmann::json VolumeLeaf::describe() const {
  if (reads_.files.empty()) return nullptr;
  const glm::ivec3 lo = block_.offset, hi = block_.offset + block_.block_dims() - 1;
  return {
      {"pieces_read", reads_.files}, {"bytes_read", reads_.bytes}, {"block", {{lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z}}}};
}

Image VolumeLeaf::render(const Camera& camera, PixelRect rect, LeafFrameStats& stats) const {
  VolumeFrameStats s;
  Image image = caster_->render_rect(camera, rect, &s);
  stats = {s.wall_seconds, s.cpu_seconds, s.samples};
  return image;
}

}  // namespace pvr
