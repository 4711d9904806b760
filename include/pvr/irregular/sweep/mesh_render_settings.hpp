#pragma once
// The knobs of the tetrahedral-mesh casters (issue 5), and what a frame reports.
// Each knob trades speed for accuracy and is measured against the naive
// reference caster in docs/performance.md.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pvr/core/knob_table.hpp"
#include "pvr/irregular/integration/segment_integration.hpp"

namespace pvr {

// How the 2-D sweep keeps the segments crossing the current ray in depth order.
// Tree: a balanced tree (the dissertation's sweep status). Incremental: the
// previous pixel's order is kept in an array and only the segments starting
// at this pixel are sorted (by their depth there, then the comparison itself)
// and placed into it by a galloping search from where the previous one went
// (the incremental 1-D sort of section 4.6) — no tree nodes, contiguous walks.
// Coherent: as Incremental, and each face's search starts from where it was
// placed on the previous scanline, reusing the order between scanlines too.
enum class DepthOrder { Tree, Incremental, Coherent };
inline constexpr EnumNames<DepthOrder, 3> kDepthOrderNames{
    "depth order",
    {{{DepthOrder::Incremental, "incremental"}, {DepthOrder::Coherent, "coherent"}, {DepthOrder::Tree, "tree"}}}};

// How the 3-D sweep gets from one scanline's slice to the next. Sweep: process
// the events between them. LockStep (section 4.4): alternate, step for step,
// between processing those events and building the next slice from scratch
// (the tetrahedra its plane cuts, found in a TetBoxTree), and take whichever
// finishes first — the cost of a slice is then the smaller of the two, which
// pays when much of the mesh lies between scanlines (meshes of disparate cell
// sizes, small images of large meshes). Buckets: no events — once a frame
// each tetrahedron is filed under the first scanline that cuts it (a counting
// sort of its projected vertices' y), and a scanline adds its bucket and drops
// the tetrahedra past their last; one cut by no scanline is never touched again.
enum class SliceUpdate { Sweep, LockStep, Buckets };
inline constexpr EnumNames<SliceUpdate, 3> kSliceUpdateNames{
    "slice update",
    {{{SliceUpdate::Sweep, "sweep"}, {SliceUpdate::LockStep, "lockstep"}, {SliceUpdate::Buckets, "buckets"}}}};

struct MeshRenderSettings {
  SegmentIntegration integration = SegmentIntegration::Exact;
  DepthOrder order = DepthOrder::Incremental;
  SliceUpdate slices = SliceUpdate::Buckets;
  int threads = 0;              // 0: all the cores OpenMP sees; bands of scanlines, each with its own sweep
  double unit_length = 0;       // world length of one opacity unit; 0: the bounding-box diagonal / 100
  double ert = 0.995;           // stop a ray once its opacity reaches this (as for regular grids); >= 1 never
  bool reference = false;       // the naive caster (every ray against every tetrahedron, sorted)
  bool scanline_stats = false;  // per-scanline counts and times (and exact active-edge counts)
  // One process: that CSV (frame,row,active_tets,active_edges,segments,events,seconds); turns scanline_stats on.
  std::string scanline_path;

  // Throws InputError when a knob is out of its table's range.
  void validate() const;
};

// The knobs, in their wire order: integration, order, slices, threads,
// unit-length, ert; reference (the naive caster, one process only) and
// scanline-stats (the command line's) off the wire.
const KnobTable<MeshRenderSettings>& mesh_knobs();

struct ScanlineStats {
  int row = 0;
  std::uint64_t active_tets = 0, active_edges = 0, segments = 0, events = 0;
  double seconds = 0;
};

struct MeshFrameStats {
  std::uint64_t events = 0;          // vertices taken from the event queue
  std::uint64_t activations = 0;     // tetrahedra entering the active set
  std::uint64_t segments = 0;        // face slices, summed over scanlines
  std::uint64_t intervals = 0;       // ray segments inside a tetrahedron integrated
  std::uint64_t pixels_covered = 0;  // pixels whose ray met the mesh
  std::uint64_t peak_active_tets = 0;
  std::uint64_t peak_queue = 0;
  std::uint64_t depth_comparisons = 0;         // segment depth comparisons of the 2-D sweeps (DepthOrder's cost)
  std::uint64_t slices_rebuilt = 0;            // lock-step: transitions the rebuild won
  std::uint64_t box_tree_bytes = 0;            // lock-step: the tree's memory (built once per mesh)
  std::uint64_t working_bytes = 0;             // the sweeps' own memory (all bands together), beyond the mesh
  std::uint64_t working_bytes_per_thread = 0;  // the largest band's sweep: what one thread holds
  double wall_seconds = 0;
  double cpu_seconds = 0;
  double unit_length = 0;
  std::vector<ScanlineStats> scanlines;  // filled with settings.scanline_stats
};

// Rows finished of the rows to do; called from the rendering threads, serialised.
using MeshProgress = std::function<void(std::size_t done, std::size_t total)>;

std::string to_string(SegmentIntegration m);
std::string to_string(DepthOrder o);
std::string to_string(SliceUpdate u);

}  // namespace pvr
