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
  PayloadReader r = reader_for(f, MessageType::Set);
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
  return std::move(w.result());
}

RenderMessage decode_render(const Frame& f) {
  PayloadReader r = reader_for(f, MessageType::Render);
  RenderMessage m;
  for (double& a : m.axis) a = r.f64();
  m.start_degrees = r.f64();
  m.end_degrees = r.f64();
  m.frames = r.u32();
  r.finish();
  for (double v : {m.axis[0], m.axis[1], m.axis[2], m.start_degrees, m.end_degrees}) {
    if (!std::isfinite(v)) throw malformed(f, "a rotation value is not a finite number");
  }
  if (m.axis[0] == 0 && m.axis[1] == 0 && m.axis[2] == 0) throw malformed(f, "the rotation axis is 0,0,0");
  if (m.frames < 1 || m.frames > 1000000) throw malformed(f, "frame count " + std::to_string(m.frames) + " is not in 1..1000000");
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
  if (m.width < 1 || m.height < 1 || m.width > std::uint32_t(kMaxImageSide) || m.height > std::uint32_t(kMaxImageSide)) {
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
