// The sweep's active-set hash map against std::unordered_map under random
// insertions, updates and deletions (backward-shift deletion keeps every
// probe run intact), through several rehashes.
#include <gtest/gtest.h>

#include <random>
#include <unordered_map>

#include "pvr/irregular/mesh/tet_slot_map.hpp"

namespace pvr {
namespace {

TEST(TetSlotMap, AgreesWithUnorderedMap) {
  std::mt19937 random(7);
  for (const std::uint32_t range : {50u, 5000u, 4000000000u}) {
    TetSlotMap map;
    std::unordered_map<std::uint32_t, std::uint32_t> truth;
    std::uniform_int_distribution<std::uint32_t> key(0, range), op(0, 9);
    for (int step = 0; step < 200000; ++step) {
      const std::uint32_t k = key(random);
      const std::uint32_t o = op(random);
      if (o < 5) {
        map.set(k, std::uint32_t(step));
        truth[k] = std::uint32_t(step);
      } else if (o < 8) {
        map.erase(k);
        truth.erase(k);
      } else {
        const auto it = truth.find(k);
        ASSERT_EQ(map.find(k), it == truth.end() ? TetSlotMap::kNone : it->second) << "step " << step;
      }
      ASSERT_EQ(map.size(), truth.size());
    }
    for (const auto& [k, v] : truth) ASSERT_EQ(map.find(k), v);
    map.clear();
    EXPECT_EQ(map.size(), 0u);
    for (const auto& [k, v] : truth) ASSERT_EQ(map.find(k), TetSlotMap::kNone);
  }
}

}  // namespace
}  // namespace pvr
