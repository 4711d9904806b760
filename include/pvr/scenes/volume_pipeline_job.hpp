#pragma once
// `mpirun -np P pvr render VOLUME ...`: a volume job through the MPI pipeline
// (section 3.3), as a VolumeScene. Same image as run_volume_render_job within a tolerance.
#include <vector>

#include "pvr/pipeline/pipeline_job.hpp"
#include "pvr/regular/partition.hpp"
#include "pvr/regular/volume_render_job.hpp"

namespace pvr {

// Call on every rank of MPI_COMM_WORLD after MPI_Init; see run_pipeline.
int run_volume_pipeline_job(const VolumeRenderJob& job, const VolumePartitioning& partitioning,
                            const PipelineOptions& options);

// Several renders in one MPI job, each with its own configuration: the clusters
// are reconfigured between them without restarting (used by tests and by pvrd).
int run_volume_pipeline_session(const std::vector<VolumeRenderJob>& jobs, const std::vector<PipelineOptions>& options,
                                const VolumePartitioning& partitioning = {});

}  // namespace pvr
