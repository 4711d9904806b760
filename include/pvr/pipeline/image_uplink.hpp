#pragma once
// The collector's connection to the pvrd session that launched `pvr serve`:
// finished frames go there as IMAGE messages (section 7.2.3: "the images are
// sent over to the pvrsh"). One per process, opened on first use and kept
// across reconfigurations; it authenticates with $PVR_SESSION_KEY.
#include <memory>
#include <string>
#include <vector>

#include "pvr/net/socket.hpp"

namespace pvr {

inline constexpr const char* kSessionKeyVariable = "PVR_SESSION_KEY";

// HELLO then AUTH with the session key, as pvr serve's connections begin.
void greet_session(Connection& c, const std::string& peer_name);

class ImageUplink {
 public:
  static ImageUplink& to(const std::string& endpoint, int rank);
  // Sends one frame; `rle` is its RLE code when the payload should be RLE.
  void send(std::uint32_t request_id, std::uint32_t frame, int width, int height, const std::vector<std::uint8_t>& rgb,
            const std::vector<std::uint8_t>* rle);

 private:
  explicit ImageUplink(Connection c) : connection_(std::move(c)) {}
  Connection connection_;
  std::string endpoint_;
};

}  // namespace pvr
