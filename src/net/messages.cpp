#include "pvr/net/messages.hpp"

#include <cmath>

#include "pvr/core/image_size.hpp"
#include "pvr/core/rle.hpp"

namespace pvr {
namespace {

PayloadReader reader_for(const Frame& f, MessageType expected) {
  if (f.type != expected) {
    throw ProtocolFailure(ProtocolError::MalformedPayload,
                          "expected a " + to_string(expected) + " frame, found " + to_string(f.type));
  }
  return PayloadReader(f.payload, to_string(f.type) + " payload");
}

ProtocolFailure malformed(const Frame& f, const std::string& what) {
  return ProtocolFailure(ProtocolError::MalformedPayload, to_string(f.type) + " payload: " + what);
}

}  // namespace

Frame make_frame(MessageType type, std::uint32_t request_id, std::vector<std::uint8_t> payload, bool reply) {
  Frame f;
  f.type = type;
  f.request_id = request_id;
  f.flags = reply ? kFlagReply : 0;
  f.payload = std::move(payload);
  return f;
}

std::vector<std::uint8_t> encode_hello(const HelloMessage& m) {
  PayloadWriter w;
  w.u16(m.lowest).u16(m.highest).string(m.peer);
  return std::move(w.result());
}

HelloMessage decode_hello(const Frame& f) {
  PayloadReader r = reader_for(f, MessageType::Hello);
  HelloMessage m;
  m.lowest = r.u16();
  m.highest = r.u16();
  m.peer = r.string();
  r.finish();
  return m;
}

std::vector<std::uint8_t> encode_text(const std::string& text) {
  PayloadWriter w;
  w.string(text);
  return std::move(w.result());
}

std::string decode_text(const Frame& f) {
  PayloadReader r(f.payload, to_string(f.type) + " payload");
  std::string s = r.string();
  r.finish();
  return s;
}

std::vector<std::uint8_t> encode_open(const OpenMessage& m) {
  PayloadWriter w;
  w.u32(m.ranks).string(m.dataset);
  return std::move(w.result());
}

OpenMessage decode_open(const Frame& f) {
  PayloadReader r = reader_for(f, MessageType::Open);
  OpenMessage m;
  m.ranks = r.u32();
  m.dataset = r.string();
  r.finish();
  return m;
}

std::vector<std::uint8_t> encode_set(const OptionList& options) {
  PayloadWriter w;
  w.u32(std::uint32_t(options.size()));
  for (const auto& [k, v] : options) w.string(k).string(v);
  return std::move(w.result());
}

OptionList decode_set(const Frame& f) {
  PayloadReader r = reader_for(f, f.type == MessageType::Tin ? MessageType::Tin : MessageType::Set);
  const std::uint32_t n = r.u32();
  // Each pair takes at least 8 bytes: a huge count cannot make us allocate.
  if (n > r.remaining() / 8) throw malformed(f, std::to_string(n) + " option pairs cannot fit in the payload");
  OptionList out;
  for (std::uint32_t i = 0; i < n; ++i) {
    std::string k = r.string();
    std::string v = r.string();
    out.emplace_back(std::move(k), std::move(v));
  }
  r.finish();
  return out;
}

std::vector<std::uint8_t> encode_render(const RenderMessage& m) {
  PayloadWriter w;
  w.f64(m.axis[0]).f64(m.axis[1]).f64(m.axis[2]).f64(m.start_degrees).f64(m.end_degrees).u32(m.frames);
  const std::string* trailing[] = {&m.time, &m.path, &m.translate};
  int last = -1;
  for (int i = 0; i < 3; ++i)
    if (!trailing[i]->empty()) last = i;
  for (int i = 0; i <= last; ++i) w.string(*trailing[i]);
  return std::move(w.result());
}

RenderMessage decode_render(const Frame& f) {
  PayloadReader r = reader_for(f, MessageType::Render);
  RenderMessage m;
  for (double& a : m.axis) a = r.f64();
  m.start_degrees = r.f64();
  m.end_degrees = r.f64();
  m.frames = r.u32();
  for (std::string* field : {&m.time, &m.path, &m.translate}) {
    if (r.remaining() == 0) break;
    *field = r.string();
    if (field->size() > 4096) throw malformed(f, "a render option longer than 4096 bytes");
  }
  r.finish();
  for (double v : {m.axis[0], m.axis[1], m.axis[2], m.start_degrees, m.end_degrees}) {
    if (!std::isfinite(v)) throw malformed(f, "a rotation value is not a finite number");
  }
  if (m.axis[0] == 0 && m.axis[1] == 0 && m.axis[2] == 0) throw malformed(f, "the rotation axis is 0,0,0");
  if ((m.frames < 1 && m.path.empty()) || m.frames > 1000000)
    throw malformed(f, "frame count " + std::to_string(m.frames) + " is not in 1..1000000");
  return m;
}

namespace {
constexpr std::size_t kTinVertexBytes = 4 + 4 + 8, kTinTriangleBytes = 3 * 4;
}

std::vector<std::uint8_t> encode_tin_part(const TinPartMessage& m) {
  PayloadWriter w;
  w.u32(m.level).f64(m.epsilon).string(m.description).f64(m.x0).f64(m.y0).f64(m.dx).f64(m.dy).u32(m.first_vertex);
  w.u32(std::uint32_t(m.vertices.size()));
  for (const auto& v : m.vertices) w.u32(std::uint32_t(v.column)).u32(std::uint32_t(v.row)).f64(v.height);
  w.u32(std::uint32_t(m.triangles.size()));
  for (const auto& t : m.triangles) w.u32(t[0]).u32(t[1]).u32(t[2]);
  return std::move(w.result());
}

TinPartMessage decode_tin_part(const Frame& f) {
  PayloadReader r = reader_for(f, MessageType::TinPart);
  TinPartMessage m;
  m.level = r.u32();
  m.epsilon = r.f64();
  m.description = r.string();
  m.x0 = r.f64();
  m.y0 = r.f64();
  m.dx = r.f64();
  m.dy = r.f64();
  m.first_vertex = r.u32();
  for (double v : {m.epsilon, m.x0, m.y0, m.dx, m.dy})
    if (!std::isfinite(v)) throw malformed(f, "epsilon or the map grid is not a finite number");
  if (!(m.epsilon >= 0)) throw malformed(f, "epsilon is negative");
  const std::uint32_t vertices = r.u32();
  if (std::uint64_t(vertices) * kTinVertexBytes > r.remaining())
    throw malformed(f, std::to_string(vertices) + " vertices need " +
                           std::to_string(std::uint64_t(vertices) * kTinVertexBytes) + " bytes, " +
                           std::to_string(r.remaining()) + " are left");
  if (std::uint64_t(m.first_vertex) + vertices > 0xffffffffull)
    throw malformed(f, "more than 2^32 vertices in a level");
  m.vertices.resize(vertices);
  for (auto& v : m.vertices) {
    v.column = std::int32_t(r.u32());
    v.row = std::int32_t(r.u32());
    v.height = r.f64();
    if (v.column < 0 || v.row < 0) throw malformed(f, "a vertex has a negative column or row");
    if (!std::isfinite(v.height)) throw malformed(f, "a vertex height is not a finite number");
  }
  const std::uint32_t triangles = r.u32();
  if (std::uint64_t(triangles) * kTinTriangleBytes != r.remaining())
    throw malformed(f, std::to_string(triangles) + " triangles need " +
                           std::to_string(std::uint64_t(triangles) * kTinTriangleBytes) + " bytes, " +
                           std::to_string(r.remaining()) + " are left");
  const std::uint64_t given = std::uint64_t(m.first_vertex) + vertices;
  m.triangles.resize(triangles);
  for (auto& t : m.triangles) {
    for (auto& corner : t) {
      corner = r.u32();
      if (corner >= given)
        throw malformed(f, "a triangle uses vertex " + std::to_string(corner) + " of " + std::to_string(given));
    }
  }
  r.finish();
  return m;
}

std::vector<std::uint8_t> encode_error(const ErrorMessage& m) {
  PayloadWriter w;
  w.u32(std::uint32_t(m.code)).string(m.message);
  return std::move(w.result());
}

ErrorMessage decode_error(const Frame& f) {
  PayloadReader r = reader_for(f, MessageType::Error);
  ErrorMessage m;
  m.code = ProtocolError(r.u32());
  m.message = r.string();
  r.finish();
  return m;
}

std::vector<std::uint8_t> encode_image(std::uint32_t frame, std::uint32_t width, std::uint32_t height,
                                       const std::vector<std::uint8_t>& rgb, ImageEncoding encoding) {
  PayloadWriter w;
  w.u32(frame).u32(width).u32(height).u8(std::uint8_t(encoding));
  if (encoding == ImageEncoding::RleRgb8) {
    const std::vector<std::uint8_t> code = rle_encode_rgb8(rgb);
    w.bytes(code.data(), code.size());
  } else {
    w.bytes(rgb.data(), rgb.size());
  }
  return std::move(w.result());
}

ImageMessage decode_image(const Frame& f) {
  PayloadReader r = reader_for(f, MessageType::Image);
  ImageMessage m;
  m.frame = r.u32();
  m.width = r.u32();
  m.height = r.u32();
  const std::uint8_t encoding = r.u8();
  if (m.width < 1 || m.height < 1 || m.width > std::uint32_t(kMaxImageSide) ||
      m.height > std::uint32_t(kMaxImageSide)) {
    throw malformed(f, "image size " + std::to_string(m.width) + "x" + std::to_string(m.height) + " is not in 1.." +
                           std::to_string(kMaxImageSide));
  }
  if (encoding > 1) throw malformed(f, "unknown pixel encoding " + std::to_string(encoding));
  m.encoding = ImageEncoding(encoding);
  m.pixels = r.rest();
  if (m.encoding == ImageEncoding::Rgb8 && m.pixels.size() != std::size_t(m.width) * m.height * 3) {
    throw malformed(f, std::to_string(m.pixels.size()) + " pixel bytes for a " + std::to_string(m.width) + "x" +
                           std::to_string(m.height) + " RGB8 image");
  }
  return m;
}

std::vector<std::uint8_t> image_rgb8(const ImageMessage& m) {
  if (m.encoding == ImageEncoding::Rgb8) return m.pixels;
  try {
    return rle_decode_rgb8(m.pixels, std::size_t(m.width) * m.height);
  } catch (const Error& e) {
    throw ProtocolFailure(ProtocolError::MalformedPayload, std::string("IMAGE payload: ") + e.what());
  }
}

}  // namespace pvr
