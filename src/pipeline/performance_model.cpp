#include "pvr/pipeline/performance_model.hpp"

#include <algorithm>
#include <map>

namespace pvr {

int compositing_depth(const BspTree& tree) {
  int depth = 0;
  for (int leaf : tree.leaves) {
    int d = 0;
    for (int n = tree.nodes[std::size_t(leaf)].parent; n >= 0; n = tree.nodes[std::size_t(n)].parent) ++d;
    depth = std::max(depth, d);
  }
  return depth;
}

std::vector<std::uint64_t> predicted_cluster_memory(const PipelineContext& ctx) {
  std::vector<std::uint64_t> out;
  for (const BspTree& tree : ctx.trees) {
    std::uint64_t sum = 0;
    for (int l = 0; l < int(tree.leaves.size()); ++l) sum += ctx.scene->leaf_bytes(tree, l);
    out.push_back(sum);
  }
  return out;
}

nlohmann::json performance_model(const PipelineContext& ctx, const nlohmann::json& ranks,
                                 const nlohmann::json& timing) {
  // t_r: per frame, the slowest renderer; its median over frames.
  std::map<std::uint64_t, double> slowest;
  std::vector<double> composite;
  std::vector<std::uint64_t> measured_memory(ctx.trees.size(), 0);
  for (const auto& r : ranks) {
    if (r.contains("frames") && r.value("role", "") == "render") {
      for (const auto& f : r["frames"]) {
        double& s = slowest[f["frame"].get<std::uint64_t>()];
        s = std::max(s, f["render_wall_seconds"].get<double>());
      }
      measured_memory[r["cluster"].get<std::size_t>()] += r["memory_bytes"]["data"].get<std::uint64_t>();
    }
    if (r.contains("compositing")) {
      for (const auto& f : r["compositing"]["frames"]) composite.push_back(f["composite_seconds"].get<double>());
    }
  }
  std::vector<double> tr;
  for (auto& [frame, s] : slowest) tr.push_back(s);
  std::sort(tr.begin(), tr.end());
  const double t_r = tr.empty() ? 0.0 : tr[tr.size() / 2];
  double t_c = 0;
  for (double c : composite) t_c += c;
  t_c = composite.empty() ? 0.0 : t_c / double(composite.size());
  int m = 0;
  for (const BspTree& t : ctx.trees) m = std::max(m, compositing_depth(t));
  nlohmann::json memory = nlohmann::json::array();
  const auto predicted = predicted_cluster_memory(ctx);
  for (std::size_t c = 0; c < predicted.size(); ++c) {
    memory.push_back({{"cluster", c}, {"predicted_bytes", predicted[c]}, {"measured_bytes", measured_memory[c]}});
  }
  return {{"t_r_seconds", t_r},
          {"t_c_seconds", t_c},
          {"m_levels", m},
          {"predicted_first_frame_seconds", t_r + m * t_c},
          {"measured_first_frame_seconds", timing.value("first_frame_latency_seconds", 0.0)},
          {"memory_per_cluster", memory}};
}

}  // namespace pvr
