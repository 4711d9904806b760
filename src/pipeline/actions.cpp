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

void put_view(ByteWriter& w, const CameraSpec& v) {
  w.put<std::int32_t>(std::int32_t(v.projection)).put(v.fov_degrees).put(v.rotation_axis).put(v.rotation_degrees);
  w.put<std::uint8_t>(v.look_at ? 1 : 0);
  if (v.look_at) w.put(v.look_at->eye).put(v.look_at->center).put(v.look_at->up);
  w.put(v.zoom).put(v.translation);
}

CameraSpec get_view(ByteReader& r) {
  CameraSpec v;
  v.projection = r.get_enum(kProjectionNames);
  v.fov_degrees = r.get<double>();
  v.rotation_axis = r.get<glm::dvec3>();
  v.rotation_degrees = r.get<double>();
  if (r.get<std::uint8_t>()) {
    LookAt l;
    l.eye = r.get<glm::dvec3>();
    l.center = r.get<glm::dvec3>();
    l.up = r.get<glm::dvec3>();
    v.look_at = l;
  }
  v.zoom = r.get<double>();
  v.translation = r.get<glm::dvec3>();
  return v;
}

std::vector<std::uint8_t> encode_reframe(std::uint32_t generation, const Rotation& rotation,
                                         std::uint32_t image_request_id) {
  ByteWriter w;
  w.put(generation)
      .put(rotation.axis)
      .put(rotation.start_degrees)
      .put(rotation.end_degrees)
      .put<std::int32_t>(rotation.frames);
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

// The job's knobs (its transfer function as text: the file need not exist on
// every rank), the pipeline's, then the scene's kind and knobs: its decoder reads the rest.
std::vector<std::uint8_t> encode_configure(const FrameJob& job, const std::string& tf_text, const Scene& scene,
                                           const PipelineOptions& o) {
  ByteWriter w;
  FrameJob sent = job;
  sent.tf = tf_text;
  frame_knobs().encode(w, sent);
  pipeline_knobs().encode(w, o);
  w.put_string(scene.kind());
  scene.encode(w);
  return std::move(w.bytes());
}

std::unique_ptr<Scene> decode_configure(ByteReader& r, const SceneDecoder& decode, FrameJob& job, std::string& tf_text,
                                        PipelineOptions& o) {
  frame_knobs().decode(r, job);
  tf_text = job.tf;
  pipeline_knobs().decode(r, o);
  const std::string kind = r.get_string();
  std::unique_ptr<Scene> scene = decode(kind, r);
  if (!scene) throw Error("configure: unknown scene kind '" + kind + "'");
  return scene;
}

}  // namespace pvr
