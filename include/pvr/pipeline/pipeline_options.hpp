#pragma once
// How the MPI pipeline is laid out and paced (the --cluster, --compositing,
// --tokens, ... flags and pvrsh's `set -cluster ...`), whatever it renders.
#include <cstdint>
#include <string>
#include <vector>

#include "pvr/core/knob_table.hpp"
#include "pvr/pipeline/cluster_layout.hpp"
#include "pvr/pipeline/compositing_strategy.hpp"

namespace pvr {

struct PipelineOptions {
  std::vector<ClusterSpec> clusters;  // empty: the default layout for the ranks mpirun gave
  Compositing compositing = Compositing::Tree;
  int tokens = 2;            // sub-images a child may send ahead of its parent (tree)
  int frames_in_flight = 4;  // the master's window limit (slow start from 1)
  // A time series: steps the data-reading ranks send ahead of the last frame requested.
  int read_ahead = 2;
  std::uint64_t memory_cap_bytes = 0;  // per rendering rank; 0: no cap
  bool discard = false;                // collector drops frames (performance runs)
  // pvr serve: the collector sends each frame as an IMAGE message to this
  // HOST:PORT (the pvrd session) instead of writing files; empty: files.
  std::string image_uplink;
  std::uint32_t image_request_id = 0;  // the RENDER request the images answer
  bool image_rle = true;               // RLE-coded IMAGE payloads, or raw RGB8
  // Throws InputError when a knob is out of its table's range.
  void validate() const;
};

// The knobs, in their wire order: the clusters (the command line's --cluster
// and --group pairs, pvrsh's -cluster and -group: parsed where they are given,
// here on the wire only), compositing, tokens, frames-in-flight, memory-cap,
// discard, and the image uplink of pvr serve (wire only). How a scene is cut
// is the scene's (scenes/).
const KnobTable<PipelineOptions>& pipeline_knobs();

}  // namespace pvr
