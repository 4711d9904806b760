#pragma once
// `mpirun -np P pvr render ...`: the MPI pipeline of section 3.3. Rank 0 (the
// master) drives every other rank through actions; see docs/cluster.md.
#include <cstdint>
#include <string>
#include <vector>

#include "pvr/pipeline/cluster_layout.hpp"
#include "pvr/regular/partition.hpp"
#include "pvr/regular/render_job.hpp"

namespace pvr {

struct PipelineOptions {
  std::vector<ClusterSpec> clusters;  // empty: the default layout for the ranks mpirun gave
  Balance balance = Balance::Content;
  int balance_supervoxel = 2;         // supervoxel edge of the grid the partition balances
  int tokens = 2;                     // sub-images a child may send ahead of its parent
  int frames_in_flight = 4;           // the master's window limit (slow start from 1)
  std::uint64_t memory_cap_bytes = 0; // per rendering rank; 0: no cap
  bool discard = false;               // collector drops frames (performance runs)
  // pvr serve: the collector sends each frame as an IMAGE message to this
  // HOST:PORT (the pvrd session) instead of writing files; empty: files.
  std::string image_uplink;
  std::uint32_t image_request_id = 0; // the RENDER request the images answer
  bool image_rle = true;              // RLE-coded IMAGE payloads, or raw RGB8
  void validate() const;
};

// Call on every rank of MPI_COMM_WORLD after MPI_Init. Rank 0 renders `job`;
// the others serve until it says quit. Returns the process's exit code.
// Errors on any rank end the whole job with a message and exit code 2 (bad
// input) or 1 (anything else), never a hang.
int run_pipeline_job(const RenderJob& job, const PipelineOptions& options);

// Several renders in one MPI job, each with its own configuration: the clusters
// are reconfigured between them without restarting (used by tests and by pvrd).
int run_pipeline_session(const std::vector<RenderJob>& jobs, const std::vector<PipelineOptions>& options);

}  // namespace pvr
