#pragma once
// Which MPI rank plays which role (section 3.3, Figure 42's option semantics).
//
//   --cluster r,N [--group g1,...,gm]   m rendering clusters of N ranks (m = 1 without --group)
//   --cluster c[,N] [--group g1,...]    compositing clusters (N defaults to the internal node
//                                       count of the tree each one serves)
//   --cluster cache,N                   a caching cluster: N ranks that read and scatter the
//                                       data (a time series' steps in turn, ahead of the frames)
//
// Rank 0 is the master, then the caching ranks, the rendering clusters, the
// compositing clusters in the order given, and the last rank is the collector.
// Rendering clusters of one group split the image by scanlines (each renders a
// band); groups take frames in turn. A rendering cluster's compositing tree has
// the shape of its BSP tree; its internal nodes are dealt breadth-first onto the
// ranks of the compositing cluster serving it (virtualisation when there are
// fewer ranks than nodes). A group without compositing clusters is composited
// on the collector.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pvr/pipeline/compositing_strategy.hpp"

namespace pvr {

enum class ClusterKind { Render, Composite, Cache };
inline constexpr EnumNames<ClusterKind, 3> kClusterKindNames{
    "cluster kind", {{{ClusterKind::Render, "r"}, {ClusterKind::Composite, "c"}, {ClusterKind::Cache, "cache"}}}};

struct ClusterSpec {
  ClusterKind kind = ClusterKind::Render;
  int size = 0;  // 0: default (compositing clusters only)
  int group = 0;
};

// One "--cluster X" with its optional following "--group G".
std::vector<ClusterSpec> parse_cluster_option(const std::string& cluster, const std::optional<std::string>& group);

struct RenderCluster {
  int group = 0;
  std::vector<int> ranks;   // one per BSP leaf
  int compositing = -1;     // index into RankLayout::composite, or -1: the collector composites
  int band = 0, bands = 1;  // this cluster's share of the image's scanlines
};

struct CompositeCluster {
  int group = 0;
  std::vector<int> ranks;
};

struct RankLayout {
  int world = 0;
  int master = 0;
  int collector = 0;
  std::vector<int> cache;  // the caching ranks; none: the master reads and scatters the data
  std::vector<RenderCluster> render;
  std::vector<CompositeCluster> composite;
  int groups = 1;

  // The rank that reads and scatters a time series' step `slot` (its frame): the
  // caching ranks in turn, or the master; slot 0 (and a static dataset) is
  // read, and partitioned, by the first of them.
  int reader_of(std::uint32_t slot) const { return cache.empty() ? master : cache[std::size_t(slot) % cache.size()]; }
  bool reads_data(int rank) const;
  // The rank hosting internal node number `bfs_index` (breadth-first) of render cluster c's tree.
  int compositor_for(int cluster, int bfs_index) const;
  std::string describe() const;
};

// "--cluster X [--group G]" pairs keep their order (a group list belongs to
// the cluster before it), so they are taken out of the arguments before the
// rest is parsed. Throws InputError for a malformed pair.
std::vector<ClusterSpec> take_cluster_arguments(std::vector<std::string>& args);

// Started by mpirun or srun (so MPI must be initialised)?
bool launched_by_mpi();

// Builds the layout for `world` ranks; with no specs, a default that uses every
// rank (about a third compositing under tree compositing; all rendering under
// binary swap, which takes no compositing cluster). Throws InputError when the
// configuration needs a different number of ranks than mpirun gave.
RankLayout make_layout(const std::vector<ClusterSpec>& specs, int world, Compositing compositing = Compositing::Tree);

// The ranks a cluster configuration needs; 0 for the default layout (any count >= 3).
int ranks_needed(const std::vector<ClusterSpec>& specs);

// Bands of the image's rows: band b of n covers rows [b h / n, (b + 1) h / n).
int band_row_begin(int band, int bands, int height);

}  // namespace pvr
