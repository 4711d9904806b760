#pragma once
// Typed MPI messages between pipeline ranks: a tag per message kind and a
// little-endian byte payload written and read field by field. Readers check
// every length against what is left before using it.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "pvr/core/error.hpp"

namespace pvr {

enum MessageTag : int {
  kTagAction = 1,     // master -> every rank: an action id and its arguments
  kTagBlock = 2,      // master/cache -> renderer: its BSP leaf's voxels
  kTagSubImage = 3,   // renderer/compositor -> compositor: a node's sub-image of a frame
  kTagToken = 4,      // compositor/collector -> child: permission to send more sub-images
  kTagBand = 5,       // compositing root -> collector: a frame's band as RGB8
  kTagFrameDone = 6,  // collector -> master: a frame is complete
  kTagReport = 7,     // every rank -> master at the end: its performance record (JSON)
  kTagFragment = 8,   // renderer -> renderer of its cluster: a frame's fragments in that one's region
};

// Every message but actions also carries the configuration generation it
// belongs to, in its MPI tag: a rank can then drop what a previous
// configuration left in flight and hold back what overtook a new Configure.
inline constexpr int kTagKinds = 16;
inline constexpr std::uint32_t kGenerations = 1024;  // tags stay below MPI's guaranteed 32767
inline int make_tag(int kind, std::uint32_t generation) { return kind + kTagKinds * int(generation % kGenerations); }
inline int tag_kind(int tag) { return tag % kTagKinds; }
inline std::uint32_t tag_generation(int tag) { return std::uint32_t(tag / kTagKinds); }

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
  // An enumerator sent as its int32 value; enumerators run from 0 to `last`.
  // A value outside them (a corrupt or mismatched message) is an error, not
  // an enumerator no switch handles.
  template <class E>
  E get_enum(E last, const char* what) {
    const std::size_t at = pos_;
    const auto v = get<std::int32_t>();
    if (v < 0 || v > std::int32_t(last)) {
      throw Error("malformed pipeline message: " + std::string(what) + " at byte " + std::to_string(at) + " is " +
                  std::to_string(v) + ", expected 0 to " + std::to_string(int(last)));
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
