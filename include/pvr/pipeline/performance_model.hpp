#pragma once
// The pipeline's performance model (section 3.5): the first image costs the
// slowest renderer's time plus one compositing step per tree level,
// t_r + m t_c; a rendering cluster holds its leaves' voxels (with ghosts).
// Predictions sit beside the measurements in the stats JSON.
#include <nlohmann/json.hpp>

#include "pvr/pipeline/pipeline_context.hpp"

namespace pvr {

// Levels of compositing above the leaves of a tree (0 for a single leaf).
int compositing_depth(const BspTree& tree);

// Bytes of voxel data each rendering cluster holds, by the partition.
std::vector<std::uint64_t> predicted_cluster_memory(const PipelineContext& ctx);

// From the ranks' records and the master's timings: t_r, t_c, m, predicted vs
// measured first-frame latency and memory per cluster.
nlohmann::json performance_model(const PipelineContext& ctx, const nlohmann::json& ranks, const nlohmann::json& timing);

}  // namespace pvr
