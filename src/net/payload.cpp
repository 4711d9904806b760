#include "pvr/net/payload.hpp"

#include <cstring>

namespace pvr {

PayloadWriter& PayloadWriter::raw(std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) out_.push_back(std::uint8_t((v >> (8 * i)) & 0xff));
  return *this;
}

PayloadWriter& PayloadWriter::f64(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, 8);
  return raw(bits, 8);
}

PayloadWriter& PayloadWriter::string(const std::string& s) {
  u32(std::uint32_t(s.size()));
  out_.insert(out_.end(), s.begin(), s.end());
  return *this;
}

PayloadWriter& PayloadWriter::bytes(const std::uint8_t* data, std::size_t n) {
  out_.insert(out_.end(), data, data + n);
  return *this;
}

void PayloadReader::need(std::size_t n) const {
  if (remaining() < n) {
    throw ProtocolFailure(ProtocolError::MalformedPayload,
                          what_ + ": a field of " + std::to_string(n) + " bytes runs past the end at byte " +
                              std::to_string(pos_) + " of " + std::to_string(bytes_.size()));
  }
}

std::uint64_t PayloadReader::raw(int n) {
  need(std::size_t(n));
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= std::uint64_t(bytes_[pos_ + std::size_t(i)]) << (8 * i);
  pos_ += std::size_t(n);
  return v;
}

double PayloadReader::f64() {
  const std::uint64_t bits = raw(8);
  double v;
  std::memcpy(&v, &bits, 8);
  return v;
}

std::string PayloadReader::string() {
  const std::uint32_t n = u32();
  need(n);
  std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
  pos_ += n;
  return s;
}

std::vector<std::uint8_t> PayloadReader::rest() {
  std::vector<std::uint8_t> out(bytes_.begin() + std::ptrdiff_t(pos_), bytes_.end());
  pos_ = bytes_.size();
  return out;
}

void PayloadReader::finish() const {
  if (remaining() != 0) {
    throw ProtocolFailure(ProtocolError::MalformedPayload,
                          what_ + ": " + std::to_string(remaining()) + " bytes left over after the last field");
  }
}

}  // namespace pvr
