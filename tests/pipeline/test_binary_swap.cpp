// Binary swap's schedule, executed here without MPI: for BSP trees of 1..16
// leaves and views from every side, the pieces the collector gets tile the band
// exactly once and equal the leaves composited front to back.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "pvr/core/view_order.hpp"
#include "pvr/pipeline/binary_swap.hpp"
#include "pvr/regular/partition.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

BspTree tree_of(int leaves) {
  Volume v;
  allocate_volume(v, {33, 25, 17}, "grid");
  for (std::size_t i = 0; i < v.values.size(); ++i) v.values[i] = float(i % 7);
  v.update_range();
  SupervoxelGrid grid(v, 2);
  grid.classify([](float, float hi) { return hi > 2.0f; });
  return build_bsp(grid, leaves, VolumeBalance::Content);
}

// A leaf's image: a random rectangle of random translucent pixels inside the band.
SubImage random_leaf_image(std::mt19937& rng, PixelRect band) {
  std::uniform_int_distribution<int> x(band.x0, band.x1), y(band.y0, band.y1);
  int x0 = x(rng), x1 = x(rng), y0 = y(rng), y1 = y(rng);
  if (x0 > x1) std::swap(x0, x1);
  if (y0 > y1) std::swap(y0, y1);
  SubImage s{{x0, y0, x1, y1}, Image(x1 - x0, y1 - y0)};
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (Pixel& p : s.pixels.pixels()) {
    const float a = u(rng);
    p = {u(rng) * a, u(rng) * a, u(rng) * a, a};
  }
  return s;
}

// Runs every leaf's schedule as the ranks would, in rounds: a step runs once what it
// waits for has been sent. Returns the collector's pieces.
std::vector<SubImage> execute(const BspTree& tree, const std::vector<SwapSchedule>& schedules,
                              std::vector<SubImage> images, const Camera& camera, glm::dvec3 spacing) {
  std::map<std::pair<int, int>, SubImage> mailbox;  // (to leaf, node) -> piece
  std::vector<std::size_t> step(schedules.size(), 0);
  std::vector<bool> sent(schedules.size(), false), done(schedules.size(), false);
  std::vector<SubImage> pieces;
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t l = 0; l < schedules.size(); ++l) {
      if (done[l]) continue;
      const SwapSchedule& s = schedules[l];
      if (step[l] == s.steps.size()) {
        if (s.to_collector) pieces.push_back(crop(images[l], s.piece));
        done[l] = progress = true;
        continue;
      }
      const SwapStep& st = s.steps[step[l]];
      if (!sent[l]) {
        for (const auto& [to, rows] : st.sends) {
          EXPECT_TRUE(mailbox.emplace(std::make_pair(to, st.node), crop(images[l], rows)).second)
              << "two pieces for one";
        }
        sent[l] = progress = true;
        if (st.kind == SwapStep::Kind::SendAway) done[l] = true;
        continue;
      }
      const auto it = mailbox.find({int(l), st.node});
      if (it == mailbox.end()) continue;
      const bool lower_front = lower_child_in_front(tree, st.node, camera, spacing);
      const SubImage mine = crop(images[l], st.keep), theirs = crop(it->second, st.keep);
      images[l] = st.lower_side == lower_front ? composite_over(mine, theirs) : composite_over(theirs, mine);
      mailbox.erase(it);
      ++step[l];
      sent[l] = false;
      progress = true;
    }
  }
  for (std::size_t l = 0; l < schedules.size(); ++l)
    EXPECT_TRUE(done[l]) << "leaf " << l << " never finished: a deadlock";
  EXPECT_TRUE(mailbox.empty()) << "pieces sent and never composited";
  return pieces;
}

TEST(BinarySwap, PiecesTileTheBandAndEqualTheLeavesInVisibilityOrder) {
  std::mt19937 rng(7);
  const glm::dvec3 spacing(1.0, 1.5, 2.0);
  const PixelRect band{0, 3, 37, 29};
  for (int leaves = 1; leaves <= 16; ++leaves) {
    const BspTree tree = tree_of(leaves);
    ASSERT_EQ(int(tree.leaves.size()), leaves);
    const std::vector<SwapSchedule> schedules = binary_swap_schedule(tree, band);
    const int pieces = binary_swap_pieces(tree);
    EXPECT_EQ(pieces & (pieces - 1), 0) << "a power of two";
    EXPECT_LE(pieces, leaves);
    // The collector's pieces: disjoint rows covering the band.
    std::vector<int> covered(std::size_t(band.y1), 0);
    int holders = 0;
    for (const SwapSchedule& s : schedules) {
      if (!s.to_collector) continue;
      ++holders;
      EXPECT_EQ(s.piece.x0, band.x0);
      EXPECT_EQ(s.piece.x1, band.x1);
      for (int y = s.piece.y0; y < s.piece.y1; ++y) ++covered[std::size_t(y)];
    }
    EXPECT_EQ(holders, pieces);
    for (int y = band.y0; y < band.y1; ++y)
      EXPECT_EQ(covered[std::size_t(y)], 1) << "row " << y << ", " << leaves << " leaves";

    for (const glm::dvec3 axis : {glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0), glm::dvec3(1, 2, 3)}) {
      for (const double angle : {0.0, 100.0, 200.0, 300.0}) {
        for (const Projection projection : {Projection::Orthographic, Projection::Perspective}) {
          CameraSpec spec;
          spec.projection = projection;
          spec.rotation_axis = axis;
          spec.rotation_degrees = angle;
          const double radius = 0.5 * glm::length(glm::dvec3(tree.dims - 1) * spacing);
          const Camera camera(spec, radius, 37, 32);
          std::vector<SubImage> images;
          for (int l = 0; l < leaves; ++l) images.push_back(random_leaf_image(rng, band));
          SubImage expected;
          for (int leaf : leaves_front_to_back(tree, camera, spacing)) {
            expected = composite_over(expected, images[std::size_t(leaf)]);
          }
          Image want(37, 32), got(37, 32);
          paste(expected, want);
          for (const SubImage& p : execute(tree, schedules, images, camera, spacing)) paste(p, got);
          float worst = 0;
          for (std::size_t i = 0; i < want.pixels().size(); ++i) {
            const Pixel a = want.pixels()[i], b = got.pixels()[i];
            worst =
                std::max({worst, std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b), std::abs(a.a - b.a)});
          }
          EXPECT_LE(worst, 1e-5f) << leaves << " leaves, axis " << axis.x << axis.y << axis.z << " angle " << angle;
        }
      }
    }
  }
}

TEST(BinarySwap, EvenTreesUseEveryRenderer) {
  // Trees of 2^k leaves split evenly down to the leaves: every rank ends with a piece.
  for (int leaves : {1, 2, 4, 8, 16}) EXPECT_EQ(binary_swap_pieces(tree_of(leaves)), leaves);
  // 3 = 1 + 2: the lone leaf sends its two halves away; 6 = 3 + 3 swaps the 2 + 2 holders.
  EXPECT_EQ(binary_swap_pieces(tree_of(3)), 2);
  EXPECT_EQ(binary_swap_pieces(tree_of(6)), 4);
  EXPECT_EQ(binary_swap_pieces(tree_of(12)), 8);
}

}  // namespace
}  // namespace pvr
