#include "pvr/core/frame_job.hpp"

#include <algorithm>
#include <cmath>

#include "pvr/core/frame_path.hpp"
#include "pvr/core/image_size.hpp"
#include "pvr/core/strings.hpp"
#include "pvr/core/transfer_function.hpp"

namespace pvr {
namespace {

std::string vector_text(const glm::dvec3& v) {
  return format_real(v.x) + "," + format_real(v.y) + "," + format_real(v.z);
}

glm::dvec3 vector_of(const std::string& text, const Spelling& sp) {
  const auto v = parse_vector3(text);
  if (!v) throw sp.refuse("X,Y,Z", text);
  return *v;
}

Knob<FrameJob> size_knob() {
  Knob<FrameJob> k = other_knob<FrameJob>({.name = "size",
                                           .help = "Image size WxH (in sessions -imagesz X,Y)",
                                           .places = kEverywhere,
                                           .session_name = "imagesz"});
  k.kind = KnobKind::Other;
  k.set = [](FrameJob& s, const std::string& text, const Spelling& sp) {
    const ImageSize size = parse_image_size(text, sp.option);
    s.width = size.width, s.height = size.height;
  };
  k.text = [](const FrameJob& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); };
  k.put = [](ByteWriter& w, const FrameJob& s) { w.put<std::int32_t>(s.width).put<std::int32_t>(s.height); };
  k.get = [](ByteReader& r, FrameJob& s) { s.width = r.get<std::int32_t>(), s.height = r.get<std::int32_t>(); };
  return k;
}

Knob<FrameJob> rotate_knob() {
  Knob<FrameJob> k = other_knob<FrameJob>({.name = "rotate",
                                           .help = "Rotation axis and frames: X,Y,Z S,E:N (one frame at 0 by default)",
                                           .places = kCli | kWire,
                                           .cli_values = 2});
  k.set = [](FrameJob& s, const std::string& text, const Spelling&) {
    const auto space = text.find(' ');
    s.rotation = parse_rotation(text.substr(0, space), space == std::string::npos ? "" : text.substr(space + 1));
  };
  k.text = [](const FrameJob& s) {
    return vector_text(s.rotation.axis) + " " + format_real(s.rotation.start_degrees) + "," +
           format_real(s.rotation.end_degrees) + ":" + std::to_string(s.rotation.frames);
  };
  k.put = [](ByteWriter& w, const FrameJob& s) {
    w.put(s.rotation.axis)
        .put(s.rotation.start_degrees)
        .put(s.rotation.end_degrees)
        .put<std::int32_t>(s.rotation.frames);
  };
  k.get = [](ByteReader& r, FrameJob& s) {
    s.rotation.axis = r.get<glm::dvec3>();
    s.rotation.start_degrees = r.get<double>();
    s.rotation.end_degrees = r.get<double>();
    s.rotation.frames = r.get<std::int32_t>();
  };
  return k;
}

// The field of view in degrees; 0 is orthographic.
Knob<FrameJob> perspective_knob() {
  Knob<FrameJob> k = other_knob<FrameJob>(
      {.name = "perspective",
       .help = "Perspective projection with this vertical field of view (degrees); 0: orthographic",
       .stats = "projection",
       .expected = "a field of view in degrees below 180 (0: orthographic)"});
  k.kind = KnobKind::Real;
  k.set = [expected = k.expected](FrameJob& s, const std::string& text, const Spelling& sp) {
    const auto fov = parse_finite_real(text);
    if (!fov || *fov < 0 || *fov >= 180) throw sp.refuse(expected, text);
    s.camera.projection = *fov > 0 ? Projection::Perspective : Projection::Orthographic;
    if (*fov > 0) s.camera.fov_degrees = *fov;
  };
  k.text = [](const FrameJob& s) {
    return s.camera.projection == Projection::Perspective ? format_real(s.camera.fov_degrees) : std::string("0");
  };
  k.put = [](ByteWriter& w, const FrameJob& s) {
    w.put<std::int32_t>(int(s.camera.projection)).put(s.camera.fov_degrees);
  };
  k.get = [](ByteReader& r, FrameJob& s) {
    s.camera.projection = r.get_enum(kProjectionNames);
    s.camera.fov_degrees = r.get<double>();
  };
  k.stats = [](const FrameJob& s) { return nlohmann::json(kProjectionNames.name(s.camera.projection)); };
  return k;
}

// The look-at view: eye turns it on (empty: off) and carries center and up on the wire.
Knob<FrameJob> eye_knob() {
  Knob<FrameJob> k = other_knob<FrameJob>(
      {.name = "eye", .help = "Look-at view: eye position X,Y,Z (replaces the rotation's view; empty: off)"});
  k.set = [](FrameJob& s, const std::string& text, const Spelling& sp) {
    if (text.empty()) {
      s.camera.look_at.reset();
      return;
    }
    LookAt l = s.camera.look_at.value_or(LookAt{});
    l.eye = vector_of(text, sp);
    s.camera.look_at = l;
  };
  k.text = [](const FrameJob& s) { return s.camera.look_at ? vector_text(s.camera.look_at->eye) : std::string(); };
  k.put = [](ByteWriter& w, const FrameJob& s) {
    const auto& l = s.camera.look_at;
    w.put<std::uint8_t>(l ? 1 : 0);
    if (l) w.put(l->eye).put(l->center).put(l->up);
  };
  k.get = [](ByteReader& r, FrameJob& s) {
    if (r.get<std::uint8_t>()) {
      LookAt l;
      l.eye = r.get<glm::dvec3>();
      l.center = r.get<glm::dvec3>();
      l.up = r.get<glm::dvec3>();
      s.camera.look_at = l;
    } else {
      s.camera.look_at.reset();
    }
  };
  return k;
}

// center and up: a field of the look-at view eye turned on (none: nothing to change).
Knob<FrameJob> look_at_field_knob(const KnobSpec& spec, glm::dvec3 LookAt::*field) {
  Knob<FrameJob> k = other_knob<FrameJob>(spec);
  k.set = [field](FrameJob& s, const std::string& text, const Spelling& sp) {
    LookAt l = s.camera.look_at.value_or(LookAt{});
    l.*field = vector_of(text, sp);
    if (s.camera.look_at) s.camera.look_at = l;
  };
  k.text = [field](const FrameJob& s) { return vector_text(s.camera.look_at.value_or(LookAt{}).*field); };
  return k;
}

// --time FIRST:LAST[:STRIDE] and --time-values T0:T1:N set one selection; time carries it on the wire.
Knob<FrameJob> time_knob() {
  Knob<FrameJob> k = other_knob<FrameJob>(
      {.name = "time",
       .help = "A time series' steps by index: FIRST:LAST[:STRIDE] (LAST included; all by default)",
       .stats = "time",
       .places = kCli | kWire});
  k.set = [](FrameJob& s, const std::string& text, const Spelling& sp) {
    s.time = trim(text).empty() ? TimeSelection{} : parse_time_indices(text, sp.option);
  };
  k.text = [](const FrameJob& s) {
    return s.time.kind == TimeSelection::Kind::Indices ? s.time.text() : std::string();
  };
  k.put = [](ByteWriter& w, const FrameJob& s) {
    w.put<std::int32_t>(std::int32_t(s.time.kind)).put(s.time.first).put(s.time.last).put(s.time.stride);
    w.put(s.time.t0).put(s.time.t1).put(s.time.count).put(s.time.from);
  };
  k.get = [](ByteReader& r, FrameJob& s) {
    const auto kind = r.get<std::int32_t>();
    if (kind < 0 || kind > int(TimeSelection::Kind::Values)) throw Error("Configure: unknown time selection");
    s.time.kind = TimeSelection::Kind(kind);
    s.time.first = r.get<long long>(), s.time.last = r.get<long long>(), s.time.stride = r.get<long long>();
    s.time.t0 = r.get<double>(), s.time.t1 = r.get<double>(), s.time.count = r.get<long long>();
    s.time.from = r.get<long long>();
  };
  k.stats = [](const FrameJob& s) { return s.time.all() ? nlohmann::json("all") : nlohmann::json(s.time.text()); };
  return k;
}

Knob<FrameJob> time_values_knob() {
  Knob<FrameJob> k = other_knob<FrameJob>(
      {.name = "time-values",
       .help = "A time series' steps nearest N times from T0 to T1 (both included): T0:T1:N (instead of --time)",
       .places = kCli});
  k.set = [](FrameJob& s, const std::string& text, const Spelling& sp) {
    s.time = trim(text).empty() ? TimeSelection{} : parse_time_values(text, sp.option);
  };
  k.text = [](const FrameJob& s) { return s.time.kind == TimeSelection::Kind::Values ? s.time.text() : std::string(); };
  return k;
}

Knob<FrameJob> path_knob() {
  Knob<FrameJob> k = other_knob<FrameJob>(
      {.name = "path",
       .help =
           "Camera path: key frames, one a line: time eye(x y z) center(x y z) up(x y z) [zoom] (docs/user-guide.md)",
       .places = kCli});
  k.set = [](FrameJob& s, const std::string& text, const Spelling&) {
    s.path = trim(text).empty() ? CameraPath{} : read_camera_path(text);
  };
  k.text = [](const FrameJob&) { return std::string(); };
  return k;
}

Knob<FrameJob> translate_knob() {
  Knob<FrameJob> k = other_knob<FrameJob>({.name = "translate",
                                           .help = "Move the view by DX,DY,DZ over N frames: DX,DY,DZ N",
                                           .places = kCli,
                                           .cli_values = 2});
  k.set = [](FrameJob& s, const std::string& text, const Spelling&) {
    const auto space = text.find(' ');
    s.translate = parse_translation(text.substr(0, space), space == std::string::npos ? "" : text.substr(space + 1));
  };
  k.text = [](const FrameJob& s) {
    return s.translate.empty() ? std::string()
                               : vector_text(s.translate.offset) + " " + std::to_string(s.translate.frames);
  };
  return k;
}

}  // namespace

void settle_frames(FrameJob& job, int series_steps) {
  const bool ranged = job.rotation.start_degrees != job.rotation.end_degrees || job.rotation.frames > 1;
  if (!job.path.empty() && ranged)
    throw InputError("--path and --rotate: a camera path gives every frame's view; leave the rotation out");
  if (!job.path.empty() && job.camera.look_at)
    throw InputError("--path and --eye: a camera path gives every frame's view; leave the look-at view out");
  struct Count {
    const char* option;
    int n;
  };
  std::vector<Count> counts = {{"--rotate", job.rotation.frames}, {"--translate", job.translate.frames}};
  if (!job.path.empty() && series_steps == 0)
    counts.push_back({"--path", job.path.frames > 0 ? job.path.frames : int(job.path.keys.size())});
  int n = series_steps;
  if (n == 0)
    for (const Count& c : counts) n = std::max(n, c.n);
  for (const Count& c : counts) {
    if (c.n != 1 && c.n != n) {
      throw InputError(std::string(c.option) + " gives " + std::to_string(c.n) + " frames where the animation has " +
                       std::to_string(n) + (series_steps ? " (one a step of the series): give N as 1 or " : ": give ") +
                       std::to_string(n));
    }
  }
  job.rotation.frames = std::max(n, 1);
}

CameraSpec frame_view(const FrameJob& job, int frame, double time) {
  CameraSpec v = job.camera;
  const Rotation& r = job.rotation;
  v.rotation_axis = r.axis;
  v.rotation_degrees = r.start_degrees + (r.end_degrees - r.start_degrees) * frame / r.frames;
  if (!job.path.empty()) {
    const CameraKey k = job.path.at(std::isnan(time) ? job.path.frame_time(frame, r.frames) : time);
    v.look_at = k.view;
    v.zoom = k.zoom;
  }
  // A series the pipeline renders in several configurations numbers its frames from first_frame.
  v.translation = job.translate.at(job.first_frame + frame, job.first_frame + r.frames);
  return v;
}

const KnobTable<FrameJob>& frame_knobs() {
  static const KnobTable<FrameJob> table({
      text_knob<FrameJob>({.name = "dataset",
                           .help = "the dataset: a file on the renderer's machine, or gen:blobs:SIZE",
                           .required = true,
                           .positional = true},
                          &FrameJob::dataset,
                          [](const std::string& v, const Spelling& sp) {
                            if (trim(v).empty()) throw sp.refuse("a file name or gen:blobs:SIZE", v);
                            return v;
                          }),
      text_knob<FrameJob>(
          {.name = "array",
           .help = "VTK XML files: the point-data array to render (\"\": the active scalars, else the first "
                   "one-component array)"},
          &FrameJob::array, [](const std::string& v, const Spelling&) { return trim(v); }),
      time_knob(),
      time_values_knob(),
      text_knob<FrameJob>(
          {.name = "tf",
           .help = "Transfer function: a file (on the renderer's machine), or an inline list \"{s r g b o} ...\"",
           .required = true},
          &FrameJob::tf,
          [](const std::string& v, const Spelling&) {
            (void)load_transfer_function(v);  // refused now, with its file and line, not at the render
            return v;
          }),
      text_knob<FrameJob>({.name = "out",
                           .help = "Output path, printf-style frame number (out/f%03d.png); .png or .exr",
                           .places = kCli | kWire,
                           .required = true},
                          &FrameJob::out_pattern),
      size_knob(),
      rotate_knob(),
      path_knob(),
      translate_knob(),
      perspective_knob(),
      real_knob<FrameJob>(
          {.name = "zoom",
           .help = "Magnification (1 frames the data's bounding sphere)",
           .expected = "a magnification from 1e-09 to 1e+09"},
          [](auto& s) -> auto& { return s.camera.zoom; }, RealRange{kMinZoom, kMaxZoom}),
      eye_knob(),
      look_at_field_knob(
          {.name = "center", .help = "Look-at view: the point looked at, X,Y,Z", .places = kCli | kSession},
          &LookAt::center),
      look_at_field_knob({.name = "up", .help = "Look-at view: the up direction X,Y,Z", .places = kCli | kSession},
                         &LookAt::up),
      text_knob<FrameJob>({.name = "stats", .help = "Write per-frame statistics as JSON", .places = kCli},
                          &FrameJob::stats_path),
      integer_knob<FrameJob>(
          {.name = "first-frame", .help = "The first frame's number in the output files' names", .places = kWire},
          &FrameJob::first_frame, 0, 100000000),
      boolean_knob<FrameJob>({.name = "quiet", .help = "No progress line or summary", .places = kCli, .cli_flag = "on"},
                             &FrameJob::quiet),
  });
  return table;
}

}  // namespace pvr
