#include "pvr/pipeline/cluster_layout.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>

#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"

namespace pvr {
namespace {

// A caching cluster's largest size: enough to hide any reading a frame can wait for.
constexpr int kMostCacheRanks = 64;

std::vector<int> parse_groups(const std::string& text) {
  std::vector<int> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto v = parse_integer(part);
    if (!v || *v < 0 || *v > 1000)
      throw InputError("--group '" + text + "': expected group numbers 0,1,... separated by commas");
    out.push_back(int(*v));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

std::vector<ClusterSpec> parse_cluster_option(const std::string& cluster, const std::optional<std::string>& group) {
  const auto comma = cluster.find(',');
  const std::string kind = cluster.substr(0, comma);
  ClusterSpec spec;
  if (kind == "r") spec.kind = ClusterKind::Render;
  else if (kind == "c") spec.kind = ClusterKind::Composite;
  else if (kind == "cache") spec.kind = ClusterKind::Cache;
  else throw InputError("--cluster '" + cluster + "': expected r,N (rendering), c[,N] (compositing) or cache,N");
  if (comma != std::string::npos) {
    const auto n = parse_integer(cluster.substr(comma + 1));
    if (!n || *n < 1 || *n > 100000)
      throw InputError("--cluster '" + cluster + "': the size must be a positive integer");
    spec.size = int(*n);
  } else if (spec.kind != ClusterKind::Composite) {
    throw InputError("--cluster '" + cluster + "': a size is needed, as in " + kind + ",4");
  }
  if (spec.kind == ClusterKind::Cache && spec.size > kMostCacheRanks) {
    throw InputError("--cluster '" + cluster + "': the caching cluster has 1 to " + std::to_string(kMostCacheRanks) +
                     " ranks");
  }
  std::vector<ClusterSpec> out;
  if (!group) {
    out.push_back(spec);
    return out;
  }
  if (spec.kind == ClusterKind::Cache) throw InputError("--group does not apply to the caching cluster");
  for (int g : parse_groups(*group)) {
    spec.group = g;
    out.push_back(spec);
  }
  return out;
}

std::vector<ClusterSpec> take_cluster_arguments(std::vector<std::string>& args) {
  std::vector<ClusterSpec> specs;
  std::vector<std::string> rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--group") throw InputError("--group must follow a --cluster option");
    if (args[i] != "--cluster") {
      rest.push_back(args[i]);
      continue;
    }
    if (i + 1 >= args.size()) throw InputError("--cluster needs a value such as r,4 or c,3");
    std::optional<std::string> group;
    if (i + 2 < args.size() && args[i + 2] == "--group") {
      if (i + 3 >= args.size()) throw InputError("--group needs a list such as 0,0,1,1");
      group = args[i + 3];
    }
    for (const auto& s : parse_cluster_option(args[i + 1], group)) specs.push_back(s);
    i += group ? 3 : 1;
  }
  args = rest;
  return specs;
}

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "SLURM_STEP_ID"}) {
    if (std::getenv(v)) return true;
  }
  return false;
}

int RankLayout::compositor_for(int cluster, int bfs_index) const {
  const RenderCluster& rc = render[std::size_t(cluster)];
  if (rc.compositing < 0) return collector;
  const auto& ranks = composite[std::size_t(rc.compositing)].ranks;
  return ranks[std::size_t(bfs_index) % ranks.size()];
}

bool RankLayout::reads_data(int rank) const {
  return cache.empty() ? rank == master : std::find(cache.begin(), cache.end(), rank) != cache.end();
}

std::string RankLayout::describe() const {
  std::ostringstream out;
  out << "rank " << master << " master";
  if (cache.size() == 1) out << ", rank " << cache[0] << " cache";
  if (cache.size() > 1) out << ", ranks " << cache.front() << "-" << cache.back() << " cache";
  for (std::size_t i = 0; i < render.size(); ++i) {
    const auto& r = render[i];
    out << "; render cluster " << i << " (group " << r.group << ", band " << r.band + 1 << "/" << r.bands << "): ranks "
        << r.ranks.front() << "-" << r.ranks.back() << ", composited by "
        << (r.compositing < 0 ? "the collector" : "compositing cluster " + std::to_string(r.compositing));
  }
  for (std::size_t i = 0; i < composite.size(); ++i) {
    out << "; compositing cluster " << i << " (group " << composite[i].group << "): ranks "
        << composite[i].ranks.front() << "-" << composite[i].ranks.back();
  }
  out << "; rank " << collector << " collector";
  return out.str();
}

int band_row_begin(int band, int bands, int height) { return int((long long)band * height / bands); }

RankLayout make_layout(const std::vector<ClusterSpec>& given, int world, Compositing compositing) {
  std::vector<ClusterSpec> specs = given;
  const bool swap = !compositing_traits(compositing).uses_compositing_ranks;  // the renderers composite
  for (const ClusterSpec& s : specs) {
    if (swap && s.kind == ClusterKind::Composite) {
      throw InputError("--compositing " + to_string(compositing) +
                       ": the rendering ranks composite themselves; drop the compositing clusters (--cluster c)");
    }
  }
  if (specs.empty()) {
    // Default: master and collector, then about a third of the rest compositing.
    const int available = world - 2;
    if (available < 1) {
      throw InputError("the MPI pipeline needs at least 3 ranks (master, renderer, collector); mpirun gave " +
                       std::to_string(world) + " (run without mpirun for a single process)");
    }
    const int compositors = !swap && available >= 3 ? std::max(1, available / 3) : 0;
    specs.push_back({ClusterKind::Render, available - compositors, 0});
    if (compositors > 0) specs.push_back({ClusterKind::Composite, compositors, 0});
  }
  RankLayout layout;
  layout.world = world;
  int next = 1;
  for (const ClusterSpec& s : specs) {
    if (s.kind != ClusterKind::Cache) continue;
    if (!layout.cache.empty()) throw InputError("--cluster cache,N given twice");
    for (int i = 0; i < s.size; ++i) layout.cache.push_back(next++);
  }
  std::map<int, std::vector<int>> render_by_group, composite_by_group;
  for (const ClusterSpec& s : specs) {
    if (s.kind != ClusterKind::Render) continue;
    RenderCluster rc;
    rc.group = s.group;
    for (int i = 0; i < s.size; ++i) rc.ranks.push_back(next++);
    render_by_group[s.group].push_back(int(layout.render.size()));
    layout.render.push_back(rc);
  }
  if (layout.render.empty()) throw InputError("--cluster: at least one rendering cluster (r,N) is needed");
  // Groups are numbered 0..G-1 in the order they appear.
  std::map<int, int> group_index;
  for (const auto& [g, clusters] : render_by_group) group_index.emplace(g, int(group_index.size()));
  for (const ClusterSpec& s : specs) {
    if (s.kind == ClusterKind::Composite && !render_by_group.count(s.group)) {
      throw InputError("--cluster c: compositing group " + std::to_string(s.group) + " has no rendering cluster");
    }
  }
  for (const ClusterSpec& s : specs) {
    if (s.kind != ClusterKind::Composite) continue;
    CompositeCluster cc;
    cc.group = s.group;
    int size = s.size;
    if (size == 0) {  // as many ranks as the largest tree it may serve has internal nodes
      for (int r : render_by_group[s.group]) size = std::max(size, int(layout.render[std::size_t(r)].ranks.size()) - 1);
      size = std::max(size, 1);
    }
    for (int i = 0; i < size; ++i) cc.ranks.push_back(next++);
    composite_by_group[s.group].push_back(int(layout.composite.size()));
    layout.composite.push_back(cc);
  }
  layout.collector = next++;
  if (world > 0 && next != world) {
    throw InputError("the cluster configuration needs " + std::to_string(next) + " ranks (master, " +
                     (layout.cache.empty() ? "" : "cache, ") +
                     "rendering and compositing clusters, collector) but mpirun gave " + std::to_string(world));
  }
  for (auto& [g, clusters] : render_by_group) {
    const auto& comps = composite_by_group[g];
    for (std::size_t j = 0; j < clusters.size(); ++j) {
      RenderCluster& rc = layout.render[std::size_t(clusters[j])];
      rc.band = int(j);
      rc.bands = int(clusters.size());
      rc.compositing = comps.empty() ? -1 : comps[j % comps.size()];
    }
  }
  // Renumber groups densely so frame f goes to group f mod G.
  for (auto& rc : layout.render) rc.group = group_index[rc.group];
  for (auto& cc : layout.composite) cc.group = group_index[cc.group];
  layout.groups = int(group_index.size());
  layout.world = next;
  return layout;
}

int ranks_needed(const std::vector<ClusterSpec>& specs) { return specs.empty() ? 0 : make_layout(specs, 0).world; }

}  // namespace pvr
