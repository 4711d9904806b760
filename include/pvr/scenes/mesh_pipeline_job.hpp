#pragma once
// `mpirun -np P pvr render MESH ...`: a tetrahedral mesh through the MPI
// pipeline (Chapter 5) as a MeshScene: sub-meshes on the rendering ranks,
// stencils to the regions' ranks, then the same compositing and collector as
// volumes. Same image as run_mesh_render_job within a tolerance.
#include "pvr/irregular/mesh_render_job.hpp"
#include "pvr/irregular/parallel/mesh_partition.hpp"
#include "pvr/pipeline/pipeline_job.hpp"

namespace pvr {

// Call on every rank of MPI_COMM_WORLD after MPI_Init; see run_pipeline.
int run_mesh_pipeline_job(const MeshRenderJob& job, MeshBalance balance, const PipelineOptions& options);

}  // namespace pvr
