#include "pvr/pipeline/pipeline_options.hpp"

namespace pvr {
namespace {

Knob<PipelineOptions> clusters_knob() {
  Knob<PipelineOptions> k = other_knob<PipelineOptions>(
      {.name = "cluster", .help = "the rendering, compositing and caching clusters", .places = kWire});
  k.put = [](ByteWriter& w, const PipelineOptions& s) {
    w.put<std::uint32_t>(std::uint32_t(s.clusters.size()));
    for (const ClusterSpec& c : s.clusters)
      w.put<std::int32_t>(int(c.kind)).put<std::int32_t>(c.size).put<std::int32_t>(c.group);
  };
  k.get = [](ByteReader& r, PipelineOptions& s) {
    s.clusters.resize(r.get<std::uint32_t>());
    for (ClusterSpec& c : s.clusters) {
      c.kind = r.get_enum(kClusterKindNames);
      c.size = r.get<std::int32_t>();
      c.group = r.get<std::int32_t>();
    }
  };
  return k;
}

// The cap in MiB on the command line and in sessions, in bytes in the options.
Knob<PipelineOptions> memory_cap_knob() {
  Knob<PipelineOptions> k = other_knob<PipelineOptions>({.name = "memory-cap",
                                                         .help = "Data memory per rendering rank, MiB (0: no cap)",
                                                         .expected = "a non-negative number of MiB"});
  k.kind = KnobKind::Real;
  k.set = [expected = k.expected](PipelineOptions& s, const std::string& text, const Spelling& sp) {
    const auto mib = parse_finite_real(text);
    if (!mib || !kNonNegative.contains(*mib)) throw sp.refuse(expected, text);
    s.memory_cap_bytes = std::uint64_t(*mib * 1024 * 1024);
  };
  k.text = [](const PipelineOptions& s) { return format_real(double(s.memory_cap_bytes) / (1024.0 * 1024.0)); };
  k.put = [](ByteWriter& w, const PipelineOptions& s) { w.put(s.memory_cap_bytes); };
  k.get = [](ByteReader& r, PipelineOptions& s) { s.memory_cap_bytes = r.get<std::uint64_t>(); };
  return k;
}

}  // namespace

const KnobTable<PipelineOptions>& pipeline_knobs() {
  static const KnobTable<PipelineOptions> table({
      clusters_knob(),
      choice_knob<PipelineOptions>(
          {.name = "compositing",
           .help = "tree (compositing ranks, the BSP tree's shape), binary-swap (the renderers swap halves) or "
                   "scanlines (meshes: Ma's scheme)",
           .stats = "compositing"},
          &PipelineOptions::compositing, kCompositingNames),
      integer_knob<PipelineOptions>(
          {.name = "tokens", .help = "Sub-images a child may send ahead of its parent", .stats = "tokens"},
          &PipelineOptions::tokens, 1, 1024),
      integer_knob<PipelineOptions>(
          {.name = "frames-in-flight", .help = "Most frames requested and not yet done", .stats = "frames_in_flight"},
          &PipelineOptions::frames_in_flight, 1, 1024),
      integer_knob<PipelineOptions>({.name = "read-ahead",
                                     .help = "A time series: steps read and sent ahead of the frame requested (the "
                                             "caching ranks', or the master's)",
                                     .stats = "read_ahead",
                                     .places = kCli | kWire},
                                    &PipelineOptions::read_ahead, 0, 64),
      memory_cap_knob(),
      boolean_knob<PipelineOptions>({.name = "discard",
                                     .help = "The frames are dropped, not written or sent (performance runs)",
                                     .places = kEverywhere,
                                     .cli_flag = "on"},
                                    &PipelineOptions::discard),
      text_knob<PipelineOptions>({.name = "image-uplink",
                                  .help = "pvr serve: the session's HOST:PORT the collector sends frames to",
                                  .places = kWire},
                                 &PipelineOptions::image_uplink),
      integer_knob<PipelineOptions>(
          {.name = "image-request-id", .help = "pvr serve: the RENDER request the frames answer", .places = kWire},
          &PipelineOptions::image_request_id, 0, std::numeric_limits<std::uint32_t>::max()),
      boolean_knob<PipelineOptions>(
          {.name = "image-rle", .help = "pvr serve: RLE-coded frames, or raw RGB8", .places = kWire},
          &PipelineOptions::image_rle),
  });
  return table;
}

void PipelineOptions::validate() const { pipeline_knobs().check(*this); }

}  // namespace pvr
