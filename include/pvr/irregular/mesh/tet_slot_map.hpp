#pragma once
// The sweep's active set: tetrahedron -> its slot in the active list, an
// open-addressing hash map (linear probing, backward-shift deletion) sized to
// the active tetrahedra — memory follows the slice, not the mesh.
#include <algorithm>
#include <cstdint>
#include <vector>

namespace pvr {

class TetSlotMap {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  TetSlotMap() { rehash(64); }

  std::uint32_t find(std::uint32_t tet) const {
    for (std::size_t i = home(tet);; i = (i + 1) & mask_) {
      if (keys_[i] == tet) return values_[i];
      if (keys_[i] == kNone) return kNone;
    }
  }
  // Inserts or updates.
  void set(std::uint32_t tet, std::uint32_t slot) {
    if (2 * (size_ + 1) > keys_.size()) rehash(2 * keys_.size());
    std::size_t i = home(tet);
    while (keys_[i] != kNone && keys_[i] != tet) i = (i + 1) & mask_;
    if (keys_[i] == kNone) ++size_;
    keys_[i] = tet;
    values_[i] = slot;
  }
  void erase(std::uint32_t tet) {
    std::size_t i = home(tet);
    while (keys_[i] != tet) {
      if (keys_[i] == kNone) return;
      i = (i + 1) & mask_;
    }
    // Backward shift: pull later entries of the probe run into the hole.
    for (std::size_t j = (i + 1) & mask_; keys_[j] != kNone; j = (j + 1) & mask_) {
      const std::size_t h = home(keys_[j]);
      // Entry j may move to i if its home is not in the cyclic range (i, j].
      if (((j - h) & mask_) >= ((j - i) & mask_)) {
        keys_[i] = keys_[j];
        values_[i] = values_[j];
        i = j;
      }
    }
    keys_[i] = kNone;
    --size_;
  }
  void clear() {
    std::fill(keys_.begin(), keys_.end(), kNone);
    size_ = 0;
  }
  std::size_t size() const { return size_; }
  std::size_t bytes() const { return keys_.capacity() * 2 * sizeof(std::uint32_t); }

 private:
  std::size_t home(std::uint32_t tet) const { return (std::uint64_t(tet) * 0x9E3779B97F4A7C15ull) >> shift_; }
  void rehash(std::size_t capacity) {
    std::vector<std::uint32_t> keys(capacity, kNone), values(capacity, 0);
    keys.swap(keys_);
    values.swap(values_);
    mask_ = capacity - 1;
    shift_ = 64 - __builtin_ctzll(capacity);
    size_ = 0;
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] != kNone) set(keys[i], values[i]);
  }

  std::vector<std::uint32_t> keys_, values_;
  std::size_t mask_ = 0, size_ = 0;
  int shift_ = 0;
};

}  // namespace pvr
