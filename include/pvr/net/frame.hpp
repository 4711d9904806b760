#pragma once
// Framing of the PVR wire protocol (docs/protocol.md): a 24-byte header, then
// the payload. FrameDecoder takes bytes as they arrive from a socket and
// yields whole frames, checking every field, and the length against a limit,
// before it allocates anything.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pvr {

enum class MessageType : std::uint16_t {
  Hello = 1,
  Auth = 2,
  Open = 3,
  Set = 4,
  Render = 5,
  Image = 6,
  Status = 7,
  Perf = 8,
  Error = 9,
  Close = 10,
  Bye = 11,
  Tin = 12,
  TinPart = 13,
};
std::optional<MessageType> message_type_from(std::uint16_t value);
std::string to_string(MessageType type);

enum class ProtocolError : std::uint32_t {
  BadMagic = 1,
  VersionMismatch = 2,
  UnknownType = 3,
  TooLong = 4,
  Truncated = 5,
  MalformedPayload = 6,
  AuthenticationFailed = 7,
  RequestFailed = 8,
};

inline constexpr std::uint16_t kProtocolVersion = 1;
inline constexpr std::size_t kHeaderSize = 24;
inline constexpr std::uint64_t kDefaultPayloadLimit = 256ull << 20;
inline constexpr std::uint32_t kFlagReply = 1;

struct Frame {
  MessageType type = MessageType::Bye;
  std::uint32_t flags = 0;
  std::uint32_t request_id = 0;
  std::vector<std::uint8_t> payload;
};

std::vector<std::uint8_t> encode_frame(const Frame& frame);

class FrameDecoder {
 public:
  explicit FrameDecoder(std::uint64_t payload_limit = kDefaultPayloadLimit) : limit_(payload_limit) {}

  // Appends received bytes. After an error nothing more is accepted.
  void feed(const std::uint8_t* data, std::size_t size);
  // The next complete frame, if one is buffered.
  std::optional<Frame> next();
  // The stream ended: a partial frame left in the buffer is a truncation.
  void finish();

  bool failed() const { return error_.has_value(); }
  ProtocolError error() const { return *error_; }
  const std::string& error_message() const { return message_; }

 private:
  void fail(ProtocolError e, std::string message);
  bool check_header();

  std::uint64_t limit_;
  std::vector<std::uint8_t> buffer_;
  std::optional<ProtocolError> error_;
  std::string message_;
};

}  // namespace pvr
