#include "pvr/net/frame.hpp"

#include <cstring>

namespace pvr {
namespace {

template <class T>
T load_le(const std::uint8_t* p) {
  T v = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) v = T(v | (T(p[i]) << (8 * i)));
  return v;
}

template <class T>
void store_le(std::vector<std::uint8_t>& out, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) out.push_back(std::uint8_t((std::uint64_t(v) >> (8 * i)) & 0xff));
}

constexpr std::uint8_t kMagic[4] = {'P', 'V', 'R', '1'};

}  // namespace

std::optional<MessageType> message_type_from(std::uint16_t value) {
  if (value < 1 || value > 13) return std::nullopt;
  return MessageType(value);
}

std::string to_string(MessageType type) {
  static const char* names[] = {"?",      "HELLO", "AUTH",  "OPEN",  "SET", "RENDER", "IMAGE",
                                "STATUS", "PERF",  "ERROR", "CLOSE", "BYE", "TIN",    "TIN_PART"};
  const auto v = std::uint16_t(type);
  return v <= 13 ? names[v] : "?";
}

std::vector<std::uint8_t> encode_frame(const Frame& frame) {
  std::vector<std::uint8_t> out(kMagic, kMagic + 4);
  out.reserve(kHeaderSize + frame.payload.size());
  store_le<std::uint16_t>(out, kProtocolVersion);
  store_le<std::uint16_t>(out, std::uint16_t(frame.type));
  store_le<std::uint32_t>(out, frame.flags);
  store_le<std::uint32_t>(out, frame.request_id);
  store_le<std::uint64_t>(out, frame.payload.size());
  out.insert(out.end(), frame.payload.begin(), frame.payload.end());
  return out;
}

void FrameDecoder::fail(ProtocolError e, std::string message) {
  error_ = e;
  message_ = std::move(message);
  buffer_.clear();
}

void FrameDecoder::feed(const std::uint8_t* data, std::size_t size) {
  if (failed()) return;
  buffer_.insert(buffer_.end(), data, data + size);
  // Reject a bad header as soon as its bytes are here, not when the payload is.
  if (buffer_.size() >= kHeaderSize) check_header();
  else if (std::memcmp(buffer_.data(), kMagic, std::min<std::size_t>(buffer_.size(), 4)) != 0) {
    fail(ProtocolError::BadMagic, "bad magic: not a PVR1 stream");
  }
}

bool FrameDecoder::check_header() {
  const std::uint8_t* h = buffer_.data();
  if (std::memcmp(h, kMagic, 4) != 0) {
    fail(ProtocolError::BadMagic, "bad magic: not a PVR1 stream");
    return false;
  }
  const auto version = load_le<std::uint16_t>(h + 4);
  if (version != kProtocolVersion) {
    fail(ProtocolError::VersionMismatch,
         "protocol version " + std::to_string(version) + ", expected " + std::to_string(kProtocolVersion));
    return false;
  }
  const auto type = load_le<std::uint16_t>(h + 6);
  if (!message_type_from(type)) {
    fail(ProtocolError::UnknownType, "unknown message type " + std::to_string(type));
    return false;
  }
  const auto length = load_le<std::uint64_t>(h + 16);
  if (length > limit_) {
    fail(ProtocolError::TooLong,
         "payload of " + std::to_string(length) + " bytes is over the limit of " + std::to_string(limit_));
    return false;
  }
  return true;
}

std::optional<Frame> FrameDecoder::next() {
  if (failed() || buffer_.size() < kHeaderSize || !check_header()) return std::nullopt;
  const std::uint8_t* h = buffer_.data();
  const auto length = load_le<std::uint64_t>(h + 16);
  if (buffer_.size() - kHeaderSize < length) return std::nullopt;
  Frame f;
  f.type = MessageType(load_le<std::uint16_t>(h + 6));
  f.flags = load_le<std::uint32_t>(h + 8);
  f.request_id = load_le<std::uint32_t>(h + 12);
  f.payload.assign(buffer_.begin() + kHeaderSize, buffer_.begin() + std::ptrdiff_t(kHeaderSize + length));
  buffer_.erase(buffer_.begin(), buffer_.begin() + std::ptrdiff_t(kHeaderSize + length));
  if (buffer_.size() >= kHeaderSize) check_header();
  return f;
}

void FrameDecoder::finish() {
  if (failed() || buffer_.empty()) return;
  fail(ProtocolError::Truncated,
       "the stream ended inside a frame (" + std::to_string(buffer_.size()) + " bytes of it arrived)");
}

}  // namespace pvr
