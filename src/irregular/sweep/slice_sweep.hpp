#pragma once
// The 3-D sweep (section 4.3; internal to irregular/): the tetrahedra the
// plane of each scanline cuts, carried down the image by events. A min-heap of
// (y, vertex) events is seeded with the external vertices and fed each
// tetrahedron's lower vertices as it becomes active; a tetrahedron ends at its
// last vertex. An event's tetrahedra are walked around its vertex from the one
// that queued it (VertexStar), so the mesh stores no incidence lists.
// Lock-step (section 4.4) races the events between two scanlines against
// rebuilding the slice from a bounding-box tree, and takes the winner.
#include <cstdint>
#include <vector>

#include "pvr/irregular/mesh/tet_box_tree.hpp"
#include "pvr/irregular/mesh/tet_mesh.hpp"
#include "pvr/irregular/mesh/tet_slot_map.hpp"
#include "pvr/irregular/mesh/vertex_star.hpp"
#include "pvr/irregular/sweep/mesh_camera.hpp"
#include "pvr/irregular/sweep/mesh_render_settings.hpp"
#include "sweep_types.hpp"

namespace pvr::sweep_detail {

struct SliceSource {
  const TetMesh& mesh;
  const MeshCamera& camera;
  const MeshRenderSettings& settings;  // scanline_stats: keep the exact active-edge count
  int width;
  const std::vector<ScreenVertex>& screen;  // every vertex's screen position, this frame's
  const TetBoxTree* tree;                   // lock-step only
};

class SliceSweep {
 public:
  // A band's sweep: from the top (the external vertices), or from one pass
  // over the tetrahedra at the band's first row.
  SliceSweep(const SliceSource& c, int row_begin, bool first_band);

  // Processes every event at or above y; with `race` (and a tree: lock-step),
  // against a rebuild of the slice at y. Counts into stats.
  void advance_to(double y, bool race, MeshFrameStats& stats);

  // The active tetrahedra; the depth orders keep their faces' places in them.
  std::vector<ActiveTet>& active() { return active_; }
  std::size_t queued() const { return heap_.size(); }
  std::int64_t active_edges() const { return active_edges_; }  // with scanline_stats
  std::size_t bytes() const;

 private:
  static const TetBoxTree& empty_tree();
  const ScreenVertex& screen(std::uint32_t v) const { return c_.screen[v]; }
  double vertex_y(std::uint32_t v) const { return screen(v).y; }
  ActiveTet make_active(std::uint32_t t) const;
  void push(std::uint32_t v, double y, std::uint32_t tet);
  void seed_external_vertices();
  void start_at(double y);
  void insert_active(const ActiveTet& a);
  Event pop();
  void advance_in_lock_step(double y);
  void consider(std::int64_t t, double y);
  void adopt_rebuilt_slice(double y);
  std::int64_t process(const Event& e);  // the tetrahedra it looked at (the lock-step's unit of work)
  void activate(std::uint32_t t);
  void count_edge_events(std::uint32_t v, const std::vector<std::uint32_t>& star);

  SliceSource c_;
  TetSlotMap slots_;                  // the active tetrahedra: their places in active_
  std::vector<std::uint8_t> queued_;  // the vertex flag: in the queue or passed
  std::vector<Event> heap_;
  std::vector<ActiveTet> active_;
  std::vector<std::uint32_t> neighbours_;
  VertexStar star_;  // the tetrahedra around the event's vertex
  std::int64_t active_edges_ = 0;
  PlaneSearch search_;
  std::vector<std::uint32_t> found_;  // lock-step: the rebuild's tetrahedra, and as a set
  TetSlotMap found_set_;
  MeshFrameStats* stats_ = nullptr;
};

}  // namespace pvr::sweep_detail
