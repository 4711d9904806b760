#pragma once
// Payload fields of the wire protocol (docs/protocol.md): little-endian
// integers and doubles, strings as a u32 byte count then the bytes. A reader
// checks every field against what is left and throws ProtocolFailure
// (malformed payload) instead of reading past the end.
#include <cstdint>
#include <string>
#include <vector>

#include "pvr/core/error.hpp"
#include "pvr/net/frame.hpp"

namespace pvr {

// A protocol violation: the peer gets an ERROR frame with this code and message.
class ProtocolFailure : public Error {
 public:
  ProtocolFailure(ProtocolError code, const std::string& message) : Error(message), code_(code) {}
  ProtocolError code() const { return code_; }

 private:
  ProtocolError code_;
};

class PayloadWriter {
 public:
  PayloadWriter& u8(std::uint8_t v) { return raw(v, 1); }
  PayloadWriter& u16(std::uint16_t v) { return raw(v, 2); }
  PayloadWriter& u32(std::uint32_t v) { return raw(v, 4); }
  PayloadWriter& u64(std::uint64_t v) { return raw(v, 8); }
  PayloadWriter& f64(double v);
  PayloadWriter& string(const std::string& s);
  PayloadWriter& bytes(const std::uint8_t* data, std::size_t n);
  std::vector<std::uint8_t>& result() { return out_; }

 private:
  PayloadWriter& raw(std::uint64_t v, int n);
  std::vector<std::uint8_t> out_;
};

class PayloadReader {
 public:
  // `what` names the message in error messages ("RENDER payload").
  PayloadReader(const std::vector<std::uint8_t>& bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}
  std::uint8_t u8() { return std::uint8_t(raw(1)); }
  std::uint16_t u16() { return std::uint16_t(raw(2)); }
  std::uint32_t u32() { return std::uint32_t(raw(4)); }
  std::uint64_t u64() { return raw(8); }
  double f64();
  std::string string();
  std::vector<std::uint8_t> rest();  // every byte left
  std::size_t remaining() const { return bytes_.size() - pos_; }
  // Throws when bytes are left over: a payload is exactly its fields.
  void finish() const;

 private:
  std::uint64_t raw(int n);
  void need(std::size_t n) const;
  const std::vector<std::uint8_t>& bytes_;
  std::string what_;
  std::size_t pos_ = 0;
};

}  // namespace pvr
