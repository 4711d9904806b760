#pragma once
// Little-endian bytes written and read field by field: the payloads of the
// pipeline's MPI messages and of the knobs' wire form (core/knob_table.hpp).
// Readers check every length against what is left before using it, and an
// enumerator against its names' table.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "pvr/core/enum_names.hpp"
#include "pvr/core/error.hpp"

namespace pvr {

class ByteWriter {
 public:
  template <class T>
  ByteWriter& put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
    return *this;
  }
  ByteWriter& put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    return *this;
  }
  ByteWriter& put_bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    bytes_.insert(bytes_.end(), p, p + n);
    return *this;
  }
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::vector<std::uint8_t>& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  // An enumerator sent as its int32 value, checked against its names' table. A
  // value outside it (a corrupt or mismatched message) is an error, not an
  // enumerator no switch handles.
  template <class E, std::size_t N>
  E get_enum(const EnumNames<E, N>& names) {
    const std::size_t at = pos_;
    const auto v = get<std::int32_t>();
    if (v < names.lowest() || v > names.highest()) {
      throw Error("malformed pipeline message: " + std::string(names.noun) + " at byte " + std::to_string(at) + " is " +
                  std::to_string(v) + ", expected " + std::to_string(names.lowest()) + " to " +
                  std::to_string(names.highest()));
    }
    return E(v);
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), std::size_t(n));
    pos_ += std::size_t(n);
    return s;
  }
  void get_bytes(void* out, std::size_t n) {
    need(n);
    std::memcpy(out, bytes_.data() + pos_, n);
    pos_ += n;
  }
  std::size_t remaining() const { return bytes_.size() - pos_; }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - pos_) {
      throw Error("malformed pipeline message: needs " + std::to_string(n) + " more bytes, has " +
                  std::to_string(bytes_.size() - pos_));
    }
  }
  const std::vector<std::uint8_t>& bytes_;
  std::size_t pos_ = 0;
};

}  // namespace pvr
