// Every field of every message the pipeline sends comes back as it went: the
// knob tables' wire form (the frame, the pipeline, each scene), the Configure
// and Reframe actions, sub-images and the wire protocol's messages. Where a
// field is an enumerator, a value outside its table is refused naming it and
// its byte, wherever the table puts it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "pvr/net/frame.hpp"
#include "pvr/net/messages.hpp"
#include "pvr/pipeline/actions.hpp"
#include "pvr/pipeline/roles.hpp"
#include "pvr/scenes/mesh_scene.hpp"
#include "pvr/scenes/scene_decoder.hpp"
#include "pvr/scenes/volume_scene.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

// A value of the knob other than the one it has in `s`, that its parser takes.
template <class S>
std::optional<std::string> another_value(const Knob<S>& k, const S& s) {
  if (!k.set || !k.text) return std::nullopt;
  const std::string now = k.text(s);
  std::vector<std::string> candidates = k.choices;
  if (k.name == "size") candidates = {"37x21"};
  if (k.name == "rotate") candidates = {"1,2,3 10,20:7"};
  if (k.name == "perspective") candidates = {"33"};
  if (k.name == "eye") candidates = {"1,2,3"};
  if (k.name == "tf") candidates = {"{0 0 0 0 0} {1 1 0.5 0.25 1}"};
  if (k.kind == KnobKind::Text && candidates.empty()) candidates = {"wire-test-value"};
  if (k.kind == KnobKind::Integer || k.kind == KnobKind::Real || k.name == "memory-cap") {
    const double v = std::stod(now);
    for (double c : {v + 1, v - 1, v * 1.5 + 0.25, v * 0.5, 0.5, 2.0, 7.0}) candidates.push_back(format_real(c));
  }
  for (const std::string& c : candidates) {
    S changed = s;
    try {
      k.set(changed, c, Spelling{k.option(false), false});
    } catch (const InputError&) {
      continue;
    }
    if (k.text(changed) != now) return c;
  }
  return std::nullopt;
}

template <class S>
S decoded(const KnobTable<S>& table, const S& s) {
  ByteWriter w;
  table.encode(w, s);
  ByteReader r(w.bytes());
  S out;
  table.decode(r, out);
  EXPECT_EQ(r.remaining(), 0u) << "bytes left after the table's last knob";
  return out;
}

// Each wire knob changed alone comes back changed, and the others as they were;
// then all of them changed at once.
template <class S>
void expect_every_knob_round_trips(const KnobTable<S>& table, const char* what) {
  const S defaults{};
  S all = defaults;
  int changed = 0;
  for (const Knob<S>& k : table.knobs()) {
    if (!k.in(kWire)) continue;
    const std::optional<std::string> value = another_value(k, defaults);
    if (!value) continue;  // set apart: the clusters
    S one = defaults;
    k.set(one, *value, Spelling{k.option(false), false});
    k.set(all, *value, Spelling{k.option(false), false});
    ++changed;
    const S back = decoded(table, one);
    for (const Knob<S>& other : table.knobs()) {
      if (!other.in(kWire) || !other.text) continue;
      EXPECT_EQ(other.text(back), other.text(one)) << what << ": " << other.name << " after changing " << k.name;
    }
  }
  EXPECT_GE(changed, 3) << what;
  const S back = decoded(table, all);
  for (const Knob<S>& k : table.knobs())
    if (k.in(kWire) && k.text) {
      EXPECT_EQ(k.text(back), k.text(all)) << what << ": " << k.name;
    }
}

TEST(WireRoundTrip, EveryKnobOfEveryTable) {
  expect_every_knob_round_trips(frame_knobs(), "frame");
  expect_every_knob_round_trips(pipeline_knobs(), "pipeline");
  expect_every_knob_round_trips(volume_scene_knobs(), "volume scene");
  expect_every_knob_round_trips(mesh_scene_knobs(), "mesh scene");
}

// The bytes each wire knob takes, in the table's order: where a knob starts.
template <class S>
std::size_t offset_of(const KnobTable<S>& table, const S& s, const Knob<S>& knob) {
  std::size_t at = 0;
  for (const Knob<S>& k : table.knobs()) {
    if (&k == &knob) return at;
    if (!k.in(kWire)) continue;
    ByteWriter w;
    k.put(w, s);
    at += w.bytes().size();
  }
  ADD_FAILURE() << knob.name << " is not in its table";
  return 0;
}

// `led_by_enumerator`: knobs of another kind whose wire form starts with one (perspective: the projection).
template <class S>
void expect_enumerators_checked(const KnobTable<S>& table, const char* what,
                                const std::vector<std::string>& led_by_enumerator = {}) {
  const S s{};
  int checked = 0;
  for (const Knob<S>& k : table.knobs()) {
    const bool enumerator =
        (k.kind == KnobKind::Choice && k.name != "field") ||  // field travels as its text
        std::find(led_by_enumerator.begin(), led_by_enumerator.end(), k.name) != led_by_enumerator.end();
    if (!k.in(kWire) || !enumerator) continue;
    ByteWriter w;
    table.encode(w, s);
    const std::size_t at = offset_of(table, s, k);
    const std::int32_t bad = std::int32_t(k.choices.size()) + 5;  // past every enumerator of the table
    std::memcpy(w.bytes().data() + at, &bad, sizeof bad);
    ByteReader r(w.bytes());
    S out;
    test::expect_error_of<Error>(
        [&] { table.decode(r, out); },
        {"malformed pipeline message", "at byte " + std::to_string(at) + " is " + std::to_string(bad)});
    ++checked;
  }
  EXPECT_GE(checked, 1) << what;
}

TEST(WireRoundTrip, AnEnumeratorOutOfItsTableIsRefusedWhereverItIs) {
  expect_enumerators_checked(frame_knobs(), "frame", {"perspective"});
  expect_enumerators_checked(pipeline_knobs(), "pipeline");
  expect_enumerators_checked(volume_scene_knobs(), "volume scene");
  expect_enumerators_checked(mesh_scene_knobs(), "mesh scene");
}

TEST(WireRoundTrip, ClustersKeepKindSizeGroupAndOrder) {
  PipelineOptions o;
  o.clusters = {{ClusterKind::Cache, 1, 0},
                {ClusterKind::Render, 4, 1},
                {ClusterKind::Composite, 0, 1},
                {ClusterKind::Render, 2, 0}};
  const PipelineOptions back = decoded(pipeline_knobs(), o);
  ASSERT_EQ(back.clusters.size(), o.clusters.size());
  for (std::size_t i = 0; i < o.clusters.size(); ++i) {
    EXPECT_EQ(back.clusters[i].kind, o.clusters[i].kind) << i;
    EXPECT_EQ(back.clusters[i].size, o.clusters[i].size) << i;
    EXPECT_EQ(back.clusters[i].group, o.clusters[i].group) << i;
  }
}

// Configure: the job, the transfer function's text, the pipeline's options and
// the scene; decoding and encoding again gives the same bytes.
TEST(WireRoundTrip, ConfigureCarriesJobOptionsAndEitherScene) {
  FrameJob job;
  job.dataset = "volume.nrrd", job.array = "density", job.out_pattern = "out/f%03d.exr";
  job.width = 321, job.height = 123;
  job.rotation = parse_rotation("0,0,1", "5,95:9");
  job.camera.projection = Projection::Perspective, job.camera.fov_degrees = 41, job.camera.zoom = 2.5;
  job.camera.look_at = LookAt{{1, 2, 3}, {0.5, 0, 0}, {0, 0, 1}};
  PipelineOptions o;
  o.clusters = {{ClusterKind::Render, 3, 0}, {ClusterKind::Composite, 1, 0}};
  o.compositing = Compositing::BinarySwap, o.tokens = 3, o.frames_in_flight = 6, o.memory_cap_bytes = 12345678;
  o.discard = true, o.image_uplink = "127.0.0.1:7470", o.image_request_id = 99, o.image_rle = false;
  VolumeSceneSettings volume;
  volume.render.step = 0.7, volume.render.shading = Shading::PhongSobel, volume.render.voxels = VoxelPrecision::UInt16;
  volume.partitioning.balance = VolumeBalance::Naive, volume.partitioning.supervoxel = 5;
  MeshSceneSettings mesh;
  mesh.source = {"grid.q", "pressure", 3};
  mesh.render.integration = SegmentIntegration::Midpoint, mesh.render.threads = 3, mesh.balance = MeshBalance::Work;
  const std::string tf = "0 0 0 0 0\n1 1 1 1 1\n";
  const std::vector<std::shared_ptr<Scene>> scenes = {std::make_shared<VolumeScene>(volume),
                                                      std::make_shared<MeshScene>(mesh)};
  for (const auto& scene : scenes) {
    const std::vector<std::uint8_t> bytes = encode_configure(job, tf, *scene, o);
    ByteReader r(bytes);
    FrameJob job2;
    std::string tf2;
    PipelineOptions o2;
    const std::unique_ptr<Scene> scene2 = decode_configure(r, decode_scene, job2, tf2, o2);
    ASSERT_NE(scene2, nullptr);
    EXPECT_EQ(r.remaining(), 0u);
    EXPECT_EQ(tf2, tf);
    EXPECT_EQ(scene2->kind(), scene->kind());
    EXPECT_EQ(scene2->settings_stats(), scene->settings_stats());
    EXPECT_EQ(encode_configure(job2, tf2, *scene2, o2), bytes) << scene->kind();
    for (const Knob<FrameJob>& k : frame_knobs().knobs())
      if (k.in(kWire) && k.text && k.name != "tf") {
        EXPECT_EQ(k.text(job2), k.text(job)) << k.name;
      }
    ASSERT_TRUE(job2.camera.look_at.has_value());
    EXPECT_EQ(job2.camera.look_at->center, job.camera.look_at->center);
    EXPECT_EQ(job2.camera.look_at->up, job.camera.look_at->up);
    for (const Knob<PipelineOptions>& k : pipeline_knobs().knobs())
      if (k.in(kWire) && k.text) {
        EXPECT_EQ(k.text(o2), k.text(o)) << k.name;
      }
  }
}

TEST(WireRoundTrip, ReframeCarriesTheRotationAndTheRequest) {
  const Rotation rotation = parse_rotation("0.5,1,0.25", "-30,60:11");
  const std::vector<std::uint8_t> bytes = encode_reframe(77, rotation, 1234);
  ByteReader r(bytes);
  std::uint32_t generation = 0, request = 0;
  Rotation back;
  decode_reframe(r, generation, back, request);
  EXPECT_EQ(generation, 77u);
  EXPECT_EQ(request, 1234u);
  EXPECT_EQ(back.axis, rotation.axis);
  EXPECT_EQ(back.start_degrees, rotation.start_degrees);
  EXPECT_EQ(back.end_degrees, rotation.end_degrees);
  EXPECT_EQ(back.frames, rotation.frames);
  EXPECT_EQ(r.remaining(), 0u);
}

TEST(WireRoundTrip, SubImagesKeepFrameClusterNodeRectangleAndPixels) {
  PipelineContext ctx;
  ctx.job.width = 40, ctx.job.height = 30;
  BspTree tree;
  tree.nodes.resize(3);
  ctx.trees = {BspTree{}, tree};
  SubImage part{{3, 4, 10, 9}, Image(7, 5)};
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) part.pixels.at(x, y) = {0.01f * float(x), 0.02f * float(y), 0.5f, 0.75f};
  const SubImageMessage m = decode_subimage(encode_subimage(42, 1, 2, part), ctx);
  EXPECT_EQ(m.frame, 42u);
  EXPECT_EQ(m.cluster, 1);
  EXPECT_EQ(m.node, 2);
  EXPECT_EQ(m.image.rect.x0, 3);
  EXPECT_EQ(m.image.rect.y1, 9);
  ASSERT_EQ(m.image.pixels.pixels().size(), part.pixels.pixels().size());
  EXPECT_EQ(std::memcmp(m.image.pixels.pixels().data(), part.pixels.pixels().data(),
                        part.pixels.pixels().size() * sizeof(Pixel)),
            0);
  test::expect_error_of<Error>([&] { decode_subimage(encode_subimage(42, 2, 0, part), ctx); }, {"unknown cluster"});
  test::expect_error_of<Error>([&] { decode_subimage(encode_subimage(42, 1, 3, part), ctx); }, {"unknown tree node"});
}

// The pvrsh <-> pvrd messages: each field of each, through a frame and back.
TEST(WireRoundTrip, ProtocolMessagesKeepEveryField) {
  const auto through = [](MessageType type, std::vector<std::uint8_t> payload) {
    const Frame sent = make_frame(type, 7, std::move(payload));
    FrameDecoder decoder;
    const std::vector<std::uint8_t> bytes = encode_frame(sent);
    decoder.feed(bytes.data(), bytes.size());
    std::optional<Frame> got = decoder.next();
    EXPECT_TRUE(got.has_value());
    EXPECT_EQ(got->request_id, 7u);
    return *got;
  };
  const HelloMessage hello =
      decode_hello(through(MessageType::Hello, encode_hello({kProtocolVersion, kProtocolVersion, "pvrsh test"})));
  EXPECT_EQ(hello.lowest, kProtocolVersion);
  EXPECT_EQ(hello.highest, kProtocolVersion);
  EXPECT_EQ(hello.peer, "pvrsh test");
  const OpenMessage open = decode_open(through(MessageType::Open, encode_open({6, "gen:blobs:64"})));
  EXPECT_EQ(open.ranks, 6u);
  EXPECT_EQ(open.dataset, "gen:blobs:64");
  const OptionList options = {{"-dataset", "a b.nrrd"}, {"-step", "0.25"}, {"-tf", "{0 0 0 0 0}"}};
  EXPECT_EQ(decode_set(through(MessageType::Set, encode_set(options))), options);
  const RenderMessage render = decode_render(through(MessageType::Render, encode_render({{0.5, 1, 0}, -10, 350, 12})));
  EXPECT_EQ(render.axis[0], 0.5);
  EXPECT_EQ(render.axis[1], 1.0);
  EXPECT_EQ(render.start_degrees, -10);
  EXPECT_EQ(render.end_degrees, 350);
  EXPECT_EQ(render.frames, 12u);
  EXPECT_TRUE(render.time.empty() && render.path.empty() && render.translate.empty());
  // The trailing options, each alone and all at once; a path's frame count may be 0 (as the file gives).
  for (const RenderMessage& m : {RenderMessage{{0, 1, 0}, 0, 90, 3, "1:3:1", "", ""},
                                 RenderMessage{{0, 1, 0}, 0, 0, 0, "", "/p/flight.path", ""},
                                 RenderMessage{{0, 1, 0}, 0, 0, 4, "", "", "1,2,3 4"},
                                 RenderMessage{{1, 0, 0}, 5, 6, 2, "0:1:1", "/f.path", "0,0,1 2"}}) {
    const RenderMessage back = decode_render(through(MessageType::Render, encode_render(m)));
    EXPECT_EQ(back.time, m.time);
    EXPECT_EQ(back.path, m.path);
    EXPECT_EQ(back.translate, m.translate);
    EXPECT_EQ(back.frames, m.frames);
  }
  EXPECT_THROW(decode_render(through(MessageType::Render, encode_render({{0, 1, 0}, 0, 0, 0}))), ProtocolFailure);
  const ErrorMessage error =
      decode_error(through(MessageType::Error, encode_error({ProtocolError::RequestFailed, "no dataset"})));
  EXPECT_EQ(error.code, ProtocolError::RequestFailed);
  EXPECT_EQ(error.message, "no dataset");
  EXPECT_EQ(decode_text(through(MessageType::Status, encode_text("{\"renders\": 3}"))), "{\"renders\": 3}");
  std::vector<std::uint8_t> rgb(4 * 3 * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = std::uint8_t(i * 7);
  for (const ImageEncoding encoding : {ImageEncoding::Rgb8, ImageEncoding::RleRgb8}) {
    const ImageMessage image = decode_image(through(MessageType::Image, encode_image(5, 4, 3, rgb, encoding)));
    EXPECT_EQ(image.frame, 5u);
    EXPECT_EQ(image.width, 4u);
    EXPECT_EQ(image.height, 3u);
    EXPECT_EQ(image.encoding, encoding);
    if (encoding == ImageEncoding::Rgb8) {
      EXPECT_EQ(image.pixels, rgb);
    }
  }
}

}  // namespace
}  // namespace pvr
