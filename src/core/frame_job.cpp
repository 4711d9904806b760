#include "pvr/core/frame_job.hpp"

#include "pvr/core/frame_path.hpp"
#include "pvr/core/image_size.hpp"
#include "pvr/core/strings.hpp"
#include "pvr/core/transfer_function.hpp"

namespace pvr {
namespace {

using S = FrameJob;

std::string vector_text(const glm::dvec3& v) {
  return format_real(v.x) + "," + format_real(v.y) + "," + format_real(v.z);
}

glm::dvec3 vector_of(const std::string& text, const Spelling& sp) {
  const auto v = parse_vector3(text);
  if (!v) throw sp.refuse("X,Y,Z", text);
  return *v;
}

Knob<S> size_knob() {
  Knob<S> k = other_knob<S>({.name = "size",
                             .help = "Image size WxH (in sessions -imagesz X,Y)",
                             .places = kEverywhere,
                             .session_name = "imagesz"});
  k.kind = KnobKind::Other;
  k.set = [](S& s, const std::string& text, const Spelling& sp) {
    const ImageSize size = parse_image_size(text, sp.option);
    s.width = size.width, s.height = size.height;
  };
  k.text = [](const S& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); };
  k.put = [](ByteWriter& w, const S& s) { w.put<std::int32_t>(s.width).put<std::int32_t>(s.height); };
  k.get = [](ByteReader& r, S& s) { s.width = r.get<std::int32_t>(), s.height = r.get<std::int32_t>(); };
  return k;
}

Knob<S> rotate_knob() {
  Knob<S> k = other_knob<S>({.name = "rotate",
                             .help = "Rotation axis and frames: X,Y,Z S,E:N (one frame at 0 by default)",
                             .places = kCli | kWire,
                             .cli_values = 2});
  k.set = [](S& s, const std::string& text, const Spelling&) {
    const auto space = text.find(' ');
    s.rotation = parse_rotation(text.substr(0, space), space == std::string::npos ? "" : text.substr(space + 1));
  };
  k.text = [](const S& s) {
    return vector_text(s.rotation.axis) + " " + format_real(s.rotation.start_degrees) + "," +
           format_real(s.rotation.end_degrees) + ":" + std::to_string(s.rotation.frames);
  };
  k.put = [](ByteWriter& w, const S& s) {
    w.put(s.rotation.axis)
        .put(s.rotation.start_degrees)
        .put(s.rotation.end_degrees)
        .put<std::int32_t>(s.rotation.frames);
  };
  k.get = [](ByteReader& r, S& s) {
    s.rotation.axis = r.get<glm::dvec3>();
    s.rotation.start_degrees = r.get<double>();
    s.rotation.end_degrees = r.get<double>();
    s.rotation.frames = r.get<std::int32_t>();
  };
  return k;
}

// The field of view in degrees; 0 is orthographic.
Knob<S> perspective_knob() {
  Knob<S> k =
      other_knob<S>({.name = "perspective",
                     .help = "Perspective projection with this vertical field of view (degrees); 0: orthographic",
                     .stats = "projection",
                     .expected = "a field of view in degrees below 180 (0: orthographic)"});
  k.kind = KnobKind::Real;
  k.set = [expected = k.expected](S& s, const std::string& text, const Spelling& sp) {
    const auto fov = parse_finite_real(text);
    if (!fov || *fov < 0 || *fov >= 180) throw sp.refuse(expected, text);
    s.camera.projection = *fov > 0 ? Projection::Perspective : Projection::Orthographic;
    if (*fov > 0) s.camera.fov_degrees = *fov;
  };
  k.text = [](const S& s) {
    return s.camera.projection == Projection::Perspective ? format_real(s.camera.fov_degrees) : std::string("0");
  };
  k.put = [](ByteWriter& w, const S& s) { w.put<std::int32_t>(int(s.camera.projection)).put(s.camera.fov_degrees); };
  k.get = [](ByteReader& r, S& s) {
    s.camera.projection = r.get_enum(kProjectionNames);
    s.camera.fov_degrees = r.get<double>();
  };
  k.stats = [](const S& s) { return nlohmann::json(kProjectionNames.name(s.camera.projection)); };
  return k;
}

// The look-at view: eye turns it on (empty: off) and carries center and up on the wire.
Knob<S> eye_knob() {
  Knob<S> k = other_knob<S>(
      {.name = "eye", .help = "Look-at view: eye position X,Y,Z (replaces the rotation's view; empty: off)"});
  k.set = [](S& s, const std::string& text, const Spelling& sp) {
    if (text.empty()) {
      s.camera.look_at.reset();
      return;
    }
    LookAt l = s.camera.look_at.value_or(LookAt{});
    l.eye = vector_of(text, sp);
    s.camera.look_at = l;
  };
  k.text = [](const S& s) { return s.camera.look_at ? vector_text(s.camera.look_at->eye) : std::string(); };
  k.put = [](ByteWriter& w, const S& s) {
    const auto& l = s.camera.look_at;
    w.put<std::uint8_t>(l ? 1 : 0);
    if (l) w.put(l->eye).put(l->center).put(l->up);
  };
  k.get = [](ByteReader& r, S& s) {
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
Knob<S> look_at_field_knob(const KnobSpec& spec, glm::dvec3 LookAt::*field) {
  Knob<S> k = other_knob<S>(spec);
  k.set = [field](S& s, const std::string& text, const Spelling& sp) {
    LookAt l = s.camera.look_at.value_or(LookAt{});
    l.*field = vector_of(text, sp);
    if (s.camera.look_at) s.camera.look_at = l;
  };
  k.text = [field](const S& s) { return vector_text(s.camera.look_at.value_or(LookAt{}).*field); };
  return k;
}

}  // namespace

const KnobTable<FrameJob>& frame_knobs() {
  static const KnobTable<S> table({
      text_knob<S>({.name = "dataset",
                    .help = "the dataset: a file on the renderer's machine, or gen:blobs:SIZE",
                    .required = true,
                    .positional = true},
                   &S::dataset,
                   [](const std::string& v, const Spelling& sp) {
                     if (trim(v).empty()) throw sp.refuse("a file name or gen:blobs:SIZE", v);
                     return v;
                   }),
      text_knob<S>({.name = "array",
                    .help = "VTK XML files: the point-data array to render (\"\": the active scalars, else the first "
                            "one-component array)"},
                   &S::array, [](const std::string& v, const Spelling&) { return trim(v); }),
      text_knob<S>(
          {.name = "tf",
           .help = "Transfer function: a file (on the renderer's machine), or an inline list \"{s r g b o} ...\"",
           .required = true},
          &S::tf,
          [](const std::string& v, const Spelling&) {
            (void)load_transfer_function(v);  // refused now, with its file and line, not at the render
            return v;
          }),
      text_knob<S>({.name = "out",
                    .help = "Output path, printf-style frame number (out/f%03d.png); .png or .exr",
                    .places = kCli | kWire,
                    .required = true},
                   &S::out_pattern),
      size_knob(),
      rotate_knob(),
      perspective_knob(),
      real_knob<S>(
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
      text_knob<S>({.name = "stats", .help = "Write per-frame statistics as JSON", .places = kCli}, &S::stats_path),
      boolean_knob<S>({.name = "quiet", .help = "No progress line or summary", .places = kCli, .cli_flag = "on"},
                      &S::quiet),
  });
  return table;
}

}  // namespace pvr
