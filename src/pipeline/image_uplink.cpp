#include "pvr/pipeline/image_uplink.hpp"

#include <cstdlib>

#include "pvr/net/messages.hpp"

namespace pvr {

void greet_session(Connection& c, const std::string& peer_name) {
  const char* key = std::getenv(kSessionKeyVariable);
  if (!key || !*key)
    throw Error(std::string("pvr serve: $") + kSessionKeyVariable + " is not set (pvr serve is started by pvrd)");
  c.send(make_frame(MessageType::Hello, 0, encode_hello({kProtocolVersion, kProtocolVersion, peer_name})));
  c.send(make_frame(MessageType::Auth, 0, encode_text(key)));
}

ImageUplink& ImageUplink::to(const std::string& endpoint, int rank) {
  static std::unique_ptr<ImageUplink> uplink;
  if (!uplink || uplink->endpoint_ != endpoint) {
    Connection c(connect_tcp(parse_endpoint(endpoint)));
    greet_session(c, "pvr serve images rank " + std::to_string(rank));
    uplink.reset(new ImageUplink(std::move(c)));
    uplink->endpoint_ = endpoint;
  }
  return *uplink;
}

void ImageUplink::send(std::uint32_t request_id, std::uint32_t frame, int width, int height,
                       const std::vector<std::uint8_t>& rgb, const std::vector<std::uint8_t>* rle) {
  PayloadWriter w;
  w.u32(frame).u32(std::uint32_t(width)).u32(std::uint32_t(height));
  w.u8(std::uint8_t(rle ? ImageEncoding::RleRgb8 : ImageEncoding::Rgb8));
  const std::vector<std::uint8_t>& pixels = rle ? *rle : rgb;
  w.bytes(pixels.data(), pixels.size());
  connection_.send(make_frame(MessageType::Image, request_id, std::move(w.result()), true));
}

}  // namespace pvr
