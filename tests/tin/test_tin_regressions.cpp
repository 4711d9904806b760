// Bugs 1 and 5 of the reliability issue, each on the input that found it (2 and
// 3: tests/io, 4: tests/regular): a use-after-free and a hang. In a
// PVR_SANITIZE build (ASan + UBSan, halting on the first report) each failed
// before its fix; in a release build they also guard the clear errors.
#include <gtest/gtest.h>

#include <chrono>
#include <future>

#include "pvr/io/height_field.hpp"
#include "pvr/tin/greedy_cuts.hpp"
#include "pvr/tin/greedy_insertion.hpp"
#include "pvr/tin/tin_checker.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

// 1. Greedy-Cuts held a reference into its per-polygon queues across calls that
// grow them (valid input, default options).
TEST(CrashRegressions, GreedyCutsOnTheEscarpmentKeepsEpsilon) {
  const HeightField dem = read_height_field(test::shared_data("terrain/landlab_west_bijou_escarpment_129x67.asc"));
  for (const Feasibility f : {Feasibility::Weak, Feasibility::Strong}) {
    GreedyCutsOptions options;
    options.epsilon = 1.0;
    options.feasibility = f;
    const Tin tin = greedy_cuts_tin(dem, options);
    const TinCheck check = check_tin(dem, tin);
    EXPECT_TRUE(check.covers_exactly_once()) << check.first_problem;
    EXPECT_LE(check.max_error, 1.0 + 1e-9);
    EXPECT_GT(tin.triangles.size(), 10u);
  }
}

// 5. Greedy insertion with a height of -1e308: the error at a vertex overflowed to
// infinity, the vertex was "inserted" again and again.
HeightField ramp_with(double extreme) {
  HeightField dem;
  dem.allocate(9, 7, "ramp");
  dem.description = "ramp";
  for (int y = 0; y < dem.height; ++y)
    for (int x = 0; x < dem.width; ++x) {
      dem.heights[dem.index(x, y)] = x + 0.5 * y;
      dem.valid[dem.index(x, y)] = 1;
    }
  dem.heights[dem.index(4, 3)] = extreme;
  dem.heights[dem.index(0, 0)] = -extreme;
  return dem;
}

template <class F>
void finishes_within_seconds(F&& f, int seconds) {
  auto done = std::async(std::launch::async, std::forward<F>(f));
  ASSERT_EQ(done.wait_for(std::chrono::seconds(seconds)), std::future_status::ready) << "did not finish: a hang";
  done.get();
}

TEST(CrashRegressions, GreedyInsertionRefusesOverflowingHeights) {
  const HeightField dem = ramp_with(-1e308);
  finishes_within_seconds(
      [&] {
        test::expect_input_error([&] { greedy_insertion(dem, 1.0, [](glm::ivec2, glm::ivec2, glm::ivec2) {}); },
                                 {"ramp", "height 1e+308", "column 0, row 0", "out of range"});
      },
      30);
}

TEST(CrashRegressions, GreedyInsertionFinishesAtTheLargestHeights) {
  const HeightField dem = ramp_with(-kMaxAbsHeight);
  finishes_within_seconds(
      [&] {
        Tin tin;
        std::vector<std::int64_t> ids(dem.heights.size(), -1);
        const auto stats = greedy_insertion(dem, 1.0, [&](glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) {
          const auto index = [&](glm::ivec2 p) {
            std::int64_t& id = ids[dem.index(p.x, p.y)];
            if (id < 0) id = std::int64_t(tin.vertices.size()), tin.vertices.push_back(p);
            return std::uint32_t(id);
          };
          tin.triangles.push_back({index(a), index(b), index(c)});
        });
        const TinCheck check = check_tin(dem, tin);
        EXPECT_TRUE(check.covers_exactly_once()) << check.first_problem;
        EXPECT_LE(stats.insertions, std::size_t(dem.width * dem.height));
      },
      30);
}

}  // namespace
}  // namespace pvr
