#include "pvr/pipeline/actions.hpp"

#include <functional>
#include <map>

#include "pvr/pipeline/serving_rank.hpp"

namespace pvr {
namespace {

using Handler = void (ServingRank::*)(ByteReader&);

// The one table: action id -> handler.
const std::map<ActionId, Handler>& action_table() {
  static const std::map<ActionId, Handler> table = {
      {ActionId::Configure, &ServingRank::configure}, {ActionId::Load, &ServingRank::load},
      {ActionId::Render, &ServingRank::render},       {ActionId::Finish, &ServingRank::finish},
      {ActionId::Quit, &ServingRank::quit},           {ActionId::Reframe, &ServingRank::reframe},
  };
  return table;
}

}  // namespace

void dispatch_action(ServingRank& rank, const std::vector<std::uint8_t>& bytes) {
  ByteReader r(bytes);
  const auto id = ActionId(r.get<std::uint32_t>());
  auto it = action_table().find(id);
  if (it == action_table().end()) throw Error("unknown action " + std::to_string(std::uint32_t(id)));
  (rank.*(it->second))(r);
}

std::vector<std::uint8_t> encode_action(ActionId id, const std::vector<std::uint8_t>& args) {
  ByteWriter w;
  w.put<std::uint32_t>(std::uint32_t(id));
  w.put_bytes(args.data(), args.size());
  return std::move(w.bytes());
}

std::vector<std::uint8_t> encode_reframe(std::uint32_t generation, const Rotation& rotation, std::uint32_t image_request_id) {
  ByteWriter w;
  w.put(generation).put(rotation.axis).put(rotation.start_degrees).put(rotation.end_degrees).put<std::int32_t>(rotation.frames);
  w.put(image_request_id);
  return std::move(w.bytes());
}

void decode_reframe(ByteReader& r, std::uint32_t& generation, Rotation& rotation, std::uint32_t& image_request_id) {
  generation = r.get<std::uint32_t>();
  rotation.axis = r.get<glm::dvec3>();
  rotation.start_degrees = r.get<double>();
  rotation.end_degrees = r.get<double>();
  rotation.frames = r.get<std::int32_t>();
  image_request_id = r.get<std::uint32_t>();
}

std::vector<std::uint8_t> encode_configure(const FrameJob& job, const std::string& tf_text, const Scene& scene,
                                           const PipelineOptions& o) {
  ByteWriter w;
  w.put_string(job.dataset).put_string(job.array).put_string(tf_text).put_string(job.out_pattern);
  w.put<std::int32_t>(job.width).put<std::int32_t>(job.height);
  w.put(job.rotation.axis).put(job.rotation.start_degrees).put(job.rotation.end_degrees).put<std::int32_t>(job.rotation.frames);
  const CameraSpec& c = job.camera;
  w.put<std::int32_t>(int(c.projection)).put(c.fov_degrees).put(c.zoom).put<std::uint8_t>(c.look_at ? 1 : 0);
  if (c.look_at) w.put(c.look_at->eye).put(c.look_at->center).put(c.look_at->up);
  w.put<std::uint32_t>(std::uint32_t(o.clusters.size()));
  for (const ClusterSpec& cs : o.clusters) w.put<std::int32_t>(int(cs.kind)).put<std::int32_t>(cs.size).put<std::int32_t>(cs.group);
  w.put<std::int32_t>(int(o.balance)).put<std::int32_t>(o.balance_supervoxel).put<std::int32_t>(int(o.compositing));
  w.put<std::int32_t>(o.tokens);
  w.put<std::int32_t>(o.frames_in_flight).put(o.memory_cap_bytes).put<std::uint8_t>(o.discard);
  w.put_string(o.image_uplink).put(o.image_request_id).put<std::uint8_t>(o.image_rle);
  // The scene last: its decoder reads the rest.
  w.put_string(scene.kind());
  scene.encode(w);
  return std::move(w.bytes());
}

std::unique_ptr<Scene> decode_configure(ByteReader& r, const SceneDecoder& decode, FrameJob& job, std::string& tf_text,
                                        PipelineOptions& o) {
  job.dataset = r.get_string();
  job.array = r.get_string();
  tf_text = r.get_string();
  job.out_pattern = r.get_string();
  job.width = r.get<std::int32_t>();
  job.height = r.get<std::int32_t>();
  job.rotation.axis = r.get<glm::dvec3>();
  job.rotation.start_degrees = r.get<double>();
  job.rotation.end_degrees = r.get<double>();
  job.rotation.frames = r.get<std::int32_t>();
  CameraSpec& c = job.camera;
  c.projection = r.get_enum(Projection::Perspective, "projection");
  c.fov_degrees = r.get<double>();
  c.zoom = r.get<double>();
  if (r.get<std::uint8_t>()) {
    LookAt l;
    l.eye = r.get<glm::dvec3>();
    l.center = r.get<glm::dvec3>();
    l.up = r.get<glm::dvec3>();
    c.look_at = l;
  } else {
    c.look_at.reset();
  }
  o.clusters.resize(r.get<std::uint32_t>());
  for (ClusterSpec& cs : o.clusters) {
    cs.kind = r.get_enum(ClusterKind::Cache, "cluster kind");
    cs.size = r.get<std::int32_t>();
    cs.group = r.get<std::int32_t>();
  }
  o.balance = r.get_enum(Balance::Naive, "balance");
  o.balance_supervoxel = r.get<std::int32_t>();
  o.compositing = r.get_enum(Compositing::Scanlines, "compositing");
  o.tokens = r.get<std::int32_t>();
  o.frames_in_flight = r.get<std::int32_t>();
  o.memory_cap_bytes = r.get<std::uint64_t>();
  o.discard = r.get<std::uint8_t>();
  o.image_uplink = r.get_string();
  o.image_request_id = r.get<std::uint32_t>();
  o.image_rle = r.get<std::uint8_t>();
  const std::string kind = r.get_string();
  std::unique_ptr<Scene> scene = decode(kind, r);
  if (!scene) throw Error("configure: unknown scene kind '" + kind + "'");
  return scene;
}

}  // namespace pvr
