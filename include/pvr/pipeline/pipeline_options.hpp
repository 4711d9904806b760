#pragma once
// How the MPI pipeline is laid out and paced (the --cluster, --balance,
// --tokens, ... flags and pvrsh's `set -cluster ...`), whatever it renders.
#include <cstdint>
#include <string>
#include <vector>

#include "pvr/core/bsp_tree.hpp"
#include "pvr/pipeline/cluster_layout.hpp"
#include "pvr/pipeline/compositing_strategy.hpp"

namespace pvr {

struct PipelineOptions {
  std::vector<ClusterSpec> clusters;  // empty: the default layout for the ranks mpirun gave
  Balance balance = Balance::Content;
  int balance_supervoxel = 2;         // supervoxel edge of the grid the partition balances
  Compositing compositing = Compositing::Tree;
  int tokens = 2;                     // sub-images a child may send ahead of its parent (tree)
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

}  // namespace pvr
