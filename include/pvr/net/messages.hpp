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
  // A time series' steps, as --time spells them (FIRST:LAST[:STRIDE]); empty: a
  // rotation of one dataset. A camera path file where the renderer runs (frames
  // 0: as many as the path gives), and a translation "DX,DY,DZ N". On the wire
  // after the rotation, in this order, up to the last one given.
  std::string time, path, translate;
};

enum class ImageEncoding : std::uint8_t { Rgb8 = 0, RleRgb8 = 1 };

struct ImageMessage {
  std::uint32_t frame = 0, width = 0, height = 0;
  ImageEncoding encoding = ImageEncoding::RleRgb8;
  std::vector<std::uint8_t> pixels;  // as encoded
};

// TIN_PART: a piece of one level of a TIN that pvrd streams back for a TIN
// request (whose payload is an option list, as SET's). Vertices are numbered
// across the level's parts: a part's vertices follow those of the parts before
// it, and its triangles may use any vertex given so far.
struct TinPartMessage {
  std::uint32_t level = 0;
  double epsilon = 0;
  std::string description;                // the DEM's, for the file's comment
  double x0 = 0, y0 = 0, dx = 1, dy = 1;  // the grid on the map (HeightField's)
  std::uint32_t first_vertex = 0;         // vertices in the level's earlier parts
  struct Vertex {
    std::int32_t column = 0, row = 0;
    double height = 0;
  };
  std::vector<Vertex> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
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
OptionList decode_set(const Frame& f);  // SET, and TIN (the same option list)
std::vector<std::uint8_t> encode_render(const RenderMessage& m);
RenderMessage decode_render(const Frame& f);  // also checks the axis is finite and not 0, frames >= 1
std::vector<std::uint8_t> encode_tin_part(const TinPartMessage& m);
// Every count is checked against the bytes left before anything is allocated;
// heights and the map grid must be finite, triangle corners among the vertices given.
TinPartMessage decode_tin_part(const Frame& f);
std::vector<std::uint8_t> encode_error(const ErrorMessage& m);
ErrorMessage decode_error(const Frame& f);

// RGB8 pixels (row-major) into an IMAGE payload, RLE-coded or not.
std::vector<std::uint8_t> encode_image(std::uint32_t frame, std::uint32_t width, std::uint32_t height,
                                       const std::vector<std::uint8_t>& rgb, ImageEncoding encoding);
ImageMessage decode_image(const Frame& f);
// The pixels of an IMAGE as RGB8, w * h * 3 bytes; ProtocolFailure when they do not decode to that.
std::vector<std::uint8_t> image_rgb8(const ImageMessage& m);

}  // namespace pvr
