// libFuzzer target: arbitrary bytes through the frame decoder (fed in uneven
// pieces, as a socket delivers them) and every frame through its payload
// decoder. Anything but a clean frame or a ProtocolFailure is a bug.
#include <cstddef>
#include <cstdint>

#include "pvr/net/messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // A small limit, so the fuzzer also reaches the length check cheaply.
  pvr::FrameDecoder decoder(1 << 20);
  std::size_t pos = 0, piece = 1;
  while (pos < size) {
    const std::size_t n = std::min(piece, size - pos);
    decoder.feed(data + pos, n);
    pos += n;
    piece = piece * 3 % 61 + 1;
    while (auto f = decoder.next()) {
      try {
        switch (f->type) {
          case pvr::MessageType::Hello: (void)pvr::decode_hello(*f); break;
          case pvr::MessageType::Open: (void)pvr::decode_open(*f); break;
          case pvr::MessageType::Set: (void)pvr::decode_set(*f); break;
          case pvr::MessageType::Tin: (void)pvr::decode_set(*f); break;
          case pvr::MessageType::TinPart: (void)pvr::decode_tin_part(*f); break;
          case pvr::MessageType::Render: (void)pvr::decode_render(*f); break;
          case pvr::MessageType::Image: (void)pvr::image_rgb8(pvr::decode_image(*f)); break;
          case pvr::MessageType::Error: (void)pvr::decode_error(*f); break;
          default: (void)pvr::decode_text(*f); break;
        }
      } catch (const pvr::ProtocolFailure&) {
        // The expected answer to a malformed payload.
      }
    }
    if (decoder.failed()) return 0;
  }
  decoder.finish();
  return 0;
}
