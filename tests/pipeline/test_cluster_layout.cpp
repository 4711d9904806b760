// Cluster options and the rank layout they give (no MPI needed).
#include <gtest/gtest.h>

#include "pvr/pipeline/cluster_layout.hpp"
#include "pvr/pipeline/pipeline_options.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

std::vector<ClusterSpec> specs(std::vector<std::string> args) { return take_cluster_arguments(args); }

TEST(ClusterLayout, Figure42) {
  // -cluster r,16 -group 0,0,1,1 ; -cluster c -group 0,0
  const RankLayout l =
      make_layout(specs({"--cluster", "r,16", "--group", "0,0,1,1", "--cluster", "c", "--group", "0,0"}), 96);
  ASSERT_EQ(l.render.size(), 4u);
  EXPECT_EQ(l.groups, 2);
  EXPECT_EQ(l.render[0].bands, 2);
  EXPECT_EQ(l.render[1].band, 1);
  EXPECT_EQ(l.render[2].compositing, -1);  // group 1 has no compositing cluster: the collector
  ASSERT_EQ(l.composite.size(), 2u);
  EXPECT_EQ(l.composite[0].ranks.size(), 15u);  // a 16-leaf tree has 15 internal nodes
  EXPECT_EQ(l.render[0].compositing, 0);
  EXPECT_EQ(l.render[1].compositing, 1);  // each cluster of the group has its own
  EXPECT_EQ(l.collector, 95);
  EXPECT_EQ(l.render[0].ranks.front(), 1);
}

TEST(ClusterLayout, VirtualisationDealsNodesBreadthFirst) {
  const RankLayout l = make_layout(specs({"--cluster", "r,8", "--cluster", "c,3"}), 13);
  EXPECT_EQ(l.compositor_for(0, 0), 9);
  EXPECT_EQ(l.compositor_for(0, 1), 10);
  EXPECT_EQ(l.compositor_for(0, 2), 11);
  EXPECT_EQ(l.compositor_for(0, 3), 9);
}

TEST(ClusterLayout, DefaultsUseEveryRank) {
  for (int world = 3; world <= 16; ++world) {
    const RankLayout l = make_layout({}, world);
    int used = 2;
    for (const auto& r : l.render) used += int(r.ranks.size());
    for (const auto& c : l.composite) used += int(c.ranks.size());
    EXPECT_EQ(used, world);
    EXPECT_EQ(l.collector, world - 1);
  }
}

TEST(ClusterLayout, BinarySwapRendersOnEveryRankAndTakesNoCompositingCluster) {
  for (int world = 3; world <= 16; ++world) {
    const RankLayout l = make_layout({}, world, Compositing::BinarySwap);
    ASSERT_EQ(l.render.size(), 1u);
    EXPECT_EQ(int(l.render[0].ranks.size()), world - 2);
    EXPECT_TRUE(l.composite.empty());
  }
  test::expect_input_error(
      [] {
        make_layout(specs({"--cluster", "r,4", "--cluster", "c,1"}), 7, Compositing::BinarySwap);
      },
      {"binary-swap", "drop the compositing clusters"});
  // The command line's --compositing: its knob's parser.
  const auto parse_compositing = [](const std::string& text) {
    PipelineOptions o;
    for (const Knob<PipelineOptions>& k : pipeline_knobs().knobs())
      if (k.name == "compositing") k.set(o, text, Spelling{"--compositing", false});
    return o.compositing;
  };
  EXPECT_EQ(parse_compositing("binary-swap"), Compositing::BinarySwap);
  test::expect_input_error([&] { parse_compositing("radix-k"); },
                           {"--compositing", "tree, binary-swap or scanlines", "radix-k"});
}

TEST(ClusterLayout, ACachingClusterReadsTheStepsInTurn) {
  const RankLayout l = make_layout(specs({"--cluster", "cache,3", "--cluster", "r,2"}), 7);
  EXPECT_EQ(l.cache, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(l.render[0].ranks, (std::vector<int>{4, 5}));
  EXPECT_EQ(l.reader_of(0), 1);
  EXPECT_EQ(l.reader_of(4), 2);
  EXPECT_TRUE(l.reads_data(3));
  EXPECT_FALSE(l.reads_data(0));
  const RankLayout none = make_layout(specs({"--cluster", "r,2"}), 4);
  EXPECT_EQ(none.reader_of(5), 0);
  EXPECT_TRUE(none.reads_data(0));
  EXPECT_NE(l.describe().find("ranks 1-3 cache"), std::string::npos) << l.describe();
}

TEST(ClusterLayout, ClearErrors) {
  test::expect_input_error([] { make_layout({}, 2); }, {"at least 3 ranks"});
  test::expect_input_error([] { make_layout(specs({"--cluster", "r,4"}), 5); }, {"needs 6 ranks", "gave 5"});
  test::expect_input_error([] { specs({"--cluster", "q,4"}); }, {"expected r,N"});
  test::expect_input_error([] { specs({"--cluster", "r"}); }, {"a size is needed"});
  test::expect_input_error([] { specs({"--cluster", "r,-1"}); }, {"positive integer"});
  test::expect_input_error([] { specs({"--cluster", "r,2", "--group", "0,x"}); }, {"--group"});
  test::expect_input_error([] { specs({"--group", "0,1"}); }, {"must follow a --cluster"});
  test::expect_input_error([] { specs({"--cluster", "cache,65"}); }, {"1 to 64"});
  test::expect_input_error([] { specs({"--cluster", "cache,0"}); }, {"positive integer"});
  test::expect_input_error([] { make_layout(specs({"--cluster", "c,1"}), 3); }, {"rendering cluster"});
  test::expect_input_error(
      [] {
        make_layout(specs({"--cluster", "r,2", "--cluster", "c,1", "--group", "3"}), 5);
      },
      {"group 3 has no rendering cluster"});
}

TEST(ClusterLayout, OtherArgumentsStay) {
  std::vector<std::string> args = {"render", "x.slc", "--cluster", "r,2", "--tokens", "3"};
  const auto s = take_cluster_arguments(args);
  EXPECT_EQ(s.size(), 1u);
  EXPECT_EQ(args, (std::vector<std::string>{"render", "x.slc", "--tokens", "3"}));
}

}  // namespace
}  // namespace pvr
