#pragma once
// The typed payloads of docs/protocol.md's message table, each with an encoder
// and a decoder that checks every field (ProtocolFailure on a malformed one).
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "pvr/net/frame.hpp"
#include "pvr/net/payload.hpp"

namespace pvr {

struct HelloMessage {
  std::uint16_t lowest = kProtocolVersion, highest = kProtocolVersion;
  std::string peer;
};

struct OpenMessage {
  std::uint32_t ranks = 0;  // 0: the daemon's default
  std::string dataset;      // may be empty: set later with -dataset
};

using OptionList = std::vector<std::pair<std::string, std::string>>;

struct RenderMessage {
  std::array<double, 3> axis{0, 1, 0};
  double start_degrees = 0, end_degrees = 0;
  std::uint32_t frames = 1;
};

enum class ImageEncoding : std::uint8_t { Rgb8 = 0, RleRgb8 = 1 };

struct ImageMessage {
  std::uint32_t frame = 0, width = 0, height = 0;
  ImageEncoding encoding = ImageEncoding::RleRgb8;
  std::vector<std::uint8_t> pixels;  // as encoded
};

struct ErrorMessage {
  ProtocolError code = ProtocolError::RequestFailed;
  std::string message;
};


Frame make_frame(MessageType type, std::uint32_t request_id, std::vector<std::uint8_t> payload, bool reply = false);

std::vector<std::uint8_t> encode_hello(const HelloMessage& m);
HelloMessage decode_hello(const Frame& f);
std::vector<std::uint8_t> encode_text(const std::string& text);  // AUTH, STATUS, PERF
std::string decode_text(const Frame& f);
std::vector<std::uint8_t> encode_open(const OpenMessage& m);
OpenMessage decode_open(const Frame& f);
std::vector<std::uint8_t> encode_set(const OptionList& options);
OptionList decode_set(const Frame& f);
std::vector<std::uint8_t> encode_render(const RenderMessage& m);
RenderMessage decode_render(const Frame& f);  // also checks the axis is finite and not 0, frames >= 1
std::vector<std::uint8_t> encode_error(const ErrorMessage& m);
ErrorMessage decode_error(const Frame& f);

// RGB8 pixels (row-major) into an IMAGE payload, RLE-coded or not.
std::vector<std::uint8_t> encode_image(std::uint32_t frame, std::uint32_t width, std::uint32_t height,
                                       const std::vector<std::uint8_t>& rgb, ImageEncoding encoding);
ImageMessage decode_image(const Frame& f);
// The pixels of an IMAGE as RGB8, w * h * 3 bytes; ProtocolFailure when they do not decode to that.
std::vector<std::uint8_t> image_rgb8(const ImageMessage& m);

}  // namespace pvr
