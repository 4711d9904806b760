// Writes the fuzzer's seed corpus: one valid frame of every message type, a
// whole handshake, and a few classic breakages, one file each.
#include <filesystem>
#include <fstream>

#include "pvr/net/messages.hpp"

using namespace pvr;

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  int n = 0;
  const auto write = [&](const std::vector<std::uint8_t>& bytes) {
    std::ofstream(dir / ("seed" + std::to_string(n++)), std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  };
  const auto frame = [](MessageType t, std::vector<std::uint8_t> p) {
    return encode_frame(make_frame(t, 7, std::move(p)));
  };
  std::vector<std::uint8_t> rgb(16 * 8 * 3, 0);
  for (std::size_t i = 0; i < rgb.size(); i += 7) rgb[i] = std::uint8_t(i);
  TinPartMessage part;
  part.description = "gen:fractal:4x4:1";
  part.vertices = {{0, 0, 1.5}, {3, 0, 2.5}, {3, 3, 0.5}, {0, 3, 4}};
  part.triangles = {{0, 1, 2}, {0, 2, 3}};
  TinPartMessage later = part;
  later.first_vertex = 4;
  later.vertices = {{1, 1, 7}};
  later.triangles = {{4, 0, 1}};
  const std::vector<std::vector<std::uint8_t>> frames = {
      frame(MessageType::Hello, encode_hello({1, 1, "pvrsh"})),
      frame(MessageType::Auth, encode_text("secret")),
      frame(MessageType::Open, encode_open({6, "neghip.slc"})),
      frame(MessageType::Set, encode_set({{"-imagesz", "512,512"}, {"-cluster", "r,4"}, {"-group", "0,1"}})),
      frame(MessageType::Render, encode_render({{0, 1, 0}, 0, 360, 8})),
      frame(MessageType::Image, encode_image(3, 16, 8, rgb, ImageEncoding::RleRgb8)),
      frame(MessageType::Image, encode_image(3, 16, 8, rgb, ImageEncoding::Rgb8)),
      frame(MessageType::Status, encode_text("{\"open\":true}")),
      frame(MessageType::Perf, encode_text("memory cluster")),
      frame(MessageType::Error, encode_error({ProtocolError::RequestFailed, "no dataset"})),
      frame(MessageType::Close, {}),
      frame(MessageType::Bye, {}),
      frame(MessageType::Tin,
            encode_set({{"-dem", "gen:fractal:64x64:1"}, {"-epsilon", "2"}, {"-method", "decimation"}})),
      frame(MessageType::TinPart, encode_tin_part(part)),
      frame(MessageType::TinPart, encode_tin_part(later)),
  };
  std::vector<std::uint8_t> all;
  for (const auto& f : frames) {
    write(f);
    all.insert(all.end(), f.begin(), f.end());
  }
  write(all);
  std::vector<std::uint8_t> truncated(frames[3].begin(), frames[3].end() - 5);
  write(truncated);
  return 0;
}
