#include "pvr/pipeline/pipeline_context.hpp"

#include <cmath>

namespace pvr {

void Outbox::send(int dest, int tag, std::vector<std::uint8_t> bytes) {
  pending_.push_back({std::move(bytes), MPI_REQUEST_NULL});
  Pending& p = pending_.back();
  bytes_sent_ += p.bytes.size();
  MPI_Isend(p.bytes.data(), int(p.bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD, &p.request);
  poll();
}

void Outbox::poll() {
  for (auto it = pending_.begin(); it != pending_.end();) {
    int done = 0;
    MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
    it = done ? pending_.erase(it) : std::next(it);
  }
}

void Outbox::drain() {
  for (auto& p : pending_) MPI_Wait(&p.request, MPI_STATUS_IGNORE);
  pending_.clear();
}

std::vector<std::uint8_t> receive(const MPI_Status& status) {
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  std::vector<std::uint8_t> bytes(std::size_t(std::max(count, 0)));
  MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return bytes;
}

Camera PipelineContext::make_camera(const CameraSpec& view) const {
  CameraSpec spec = view;
  if (spec.look_at) {  // given in the data's coordinates; the camera's are centred on the grid
    spec.look_at->eye -= centre;
    spec.look_at->center -= centre;
  }
  const double radius = 0.5 * glm::length(glm::dvec3(dims - 1) * spacing);
  return Camera(spec, radius, job.width, job.height);
}

int PipelineContext::host_of(int cluster, int node) const {
  const BspNode& n = trees[std::size_t(cluster)].nodes[std::size_t(node)];
  if (n.axis < 0) return layout.render[std::size_t(cluster)].ranks[std::size_t(n.leaf)];
  return layout.compositor_for(cluster, bfs_index[std::size_t(cluster)][std::size_t(node)]);
}

PixelRect PipelineContext::band_rect(int cluster) const {
  const RenderCluster& rc = layout.render[std::size_t(cluster)];
  return {0, band_row_begin(rc.band, rc.bands, job.height), job.width,
          band_row_begin(rc.band + 1, rc.bands, job.height)};
}

FrameJob PipelineContext::job_of_slot(std::uint32_t slot) const {
  FrameJob j = job;
  if (series) {
    const long long step = (long long)series->steps.at(slot);
    j.time = {.kind = TimeSelection::Kind::Indices, .first = step, .last = step, .stride = 1};
    j.rotation.frames = 1;
  }
  return j;
}

std::vector<std::uint8_t> encode_trees(const ScenePartition& partition) {
  ByteWriter w;
  w.put(partition.dims)
      .put(partition.spacing)
      .put(partition.centre)
      .put(partition.data_key)
      .put<std::uint32_t>(std::uint32_t(partition.trees.size()));
  for (const BspTree& t : partition.trees) {
    w.put<std::int32_t>(t.supervoxel).put(t.dims).put<std::uint32_t>(std::uint32_t(t.nodes.size()));
    for (const BspNode& n : t.nodes) w.put(n);
    w.put<std::uint32_t>(std::uint32_t(t.leaves.size()));
    for (int l : t.leaves) w.put<std::int32_t>(l);
  }
  return std::move(w.bytes());
}

void decode_trees(const std::vector<std::uint8_t>& bytes, PipelineContext& ctx) {
  ByteReader r(bytes);
  ctx.dims = r.get<glm::ivec3>();
  ctx.spacing = r.get<glm::dvec3>();
  ctx.centre = r.get<glm::dvec3>();
  ctx.data_key = r.get<std::uint64_t>();
  const auto count = r.get<std::uint32_t>();
  ctx.trees.assign(count, BspTree{});
  ctx.bfs_index.assign(count, {});
  for (auto& t : ctx.trees) {
    t.supervoxel = r.get<std::int32_t>();
    t.dims = r.get<glm::ivec3>();
    t.nodes.resize(r.get<std::uint32_t>());
    for (auto& n : t.nodes) n = r.get<BspNode>();
    t.leaves.resize(r.get<std::uint32_t>());
    for (auto& l : t.leaves) l = r.get<std::int32_t>();
  }
  for (std::size_t c = 0; c < ctx.trees.size(); ++c) {
    const auto order = ctx.trees[c].internal_breadth_first();
    ctx.bfs_index[c].assign(ctx.trees[c].nodes.size(), -1);
    for (std::size_t i = 0; i < order.size(); ++i) ctx.bfs_index[c][std::size_t(order[i])] = int(i);
  }
}

}  // namespace pvr
