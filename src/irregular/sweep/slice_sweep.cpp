#include "slice_sweep.hpp"

#include "active_tets.hpp"

#include <algorithm>
#include <cmath>

namespace pvr::sweep_detail {

SliceSweep::SliceSweep(const SliceSource& c, int row_begin, bool first_band)
    : c_(c), queued_(c.mesh.positions.size(), 0), search_(c.tree ? *c.tree : empty_tree()) {
  if (first_band) {
    seed_external_vertices();
  } else {
    start_at(MeshCamera::sample_y(row_begin));
  }
}

const TetBoxTree& SliceSweep::empty_tree() {
  static const TetBoxTree empty{TetMesh{}};
  return empty;
}

void SliceSweep::advance_to(double y, bool race, MeshFrameStats& stats) {
  stats_ = &stats;
  if (race && c_.tree) {
    advance_in_lock_step(y);
  } else {
    while (!heap_.empty() && heap_.front().y <= y) process(pop());
  }
}

std::size_t SliceSweep::bytes() const {
  return found_set_.bytes() + found_.capacity() * sizeof(std::uint32_t) + slots_.bytes() + queued_.capacity() +
         heap_.capacity() * sizeof(Event) + active_.capacity() * sizeof(ActiveTet) +
         neighbours_.capacity() * sizeof(std::uint32_t) + star_.bytes();
}

ActiveTet SliceSweep::make_active(std::uint32_t t) const {
  return sweep_detail::make_active(c_.mesh, c_.camera, c_.screen, t);
}

void SliceSweep::push(std::uint32_t v, double y, std::uint32_t tet) {
  queued_[v] = 1;
  heap_.push_back({y, v, tet});
  std::push_heap(heap_.begin(), heap_.end(), LaterEvent{});
}

// The dissertation's seeding: a vertex none of whose neighbours precedes it
// in sweep order lies on the boundary (an interior vertex's star surrounds
// it), so the external vertices are enough; the rest are fed lazily.
void SliceSweep::seed_external_vertices() {
  const auto& m = c_.mesh;
  for (std::size_t i = 0; i < m.external_vertices.size(); ++i)
    push(m.external_vertices[i], screen(m.external_vertices[i]).y, m.external_vertex_tets[i]);
}

// A band starting below the top: the state after every event at or above y,
// from one pass over the tetrahedra (those crossing y are active and queue
// their vertices below it), plus the external vertices below y.
void SliceSweep::start_at(double y) {
  const auto& tets = c_.mesh.tets;
  for (std::uint32_t t = 0; t < tets.size(); ++t) {
    // Its y range first (cheap), the whole active record only when it crosses y.
    double lo = INFINITY, hi = -INFINITY;
    for (std::uint32_t v : tets[t]) {
      const double vy = vertex_y(v);
      lo = std::min(lo, vy), hi = std::max(hi, vy);
    }
    if (hi < y || lo > y) continue;  // above the band (no event of it comes) or below (activated later)
    const ActiveTet a = make_active(t);
    if (a.s[a.order[3]].y > y && a.s[a.order[0]].y <= y) {
      insert_active(a);
      for (int i = 0; i < 4; ++i) {
        const std::uint32_t v = tets[t][std::size_t(i)];
        if (!queued_[v] && a.s[i].y > y) push(v, a.s[i].y, t);
      }
    }
  }
  for (std::size_t i = 0; i < c_.mesh.external_vertices.size(); ++i) {
    const std::uint32_t v = c_.mesh.external_vertices[i];
    if (!queued_[v]) {
      const double vy = vertex_y(v);
      if (vy > y) push(v, vy, c_.mesh.external_vertex_tets[i]);
    }
  }
  if (c_.settings.scanline_stats) active_edges_ = count_edges_crossing(c_.mesh, active_, y);
}

void SliceSweep::insert_active(const ActiveTet& a) {
  slots_.set(a.tet, std::uint32_t(active_.size()));
  active_.push_back(a);
}

Event SliceSweep::pop() {
  const Event e = heap_.front();
  std::pop_heap(heap_.begin(), heap_.end(), LaterEvent{});
  heap_.pop_back();
  return e;
}

// Lock-step (SliceUpdate::LockStep): one event of the sweep, then as many
// steps of the slice's rebuild as that event touched tetrahedra, until one
// of the two reaches the scanline.
void SliceSweep::advance_in_lock_step(double y) {
  const Camera& cam = c_.camera.camera();
  glm::dvec3 normal;
  double offset;
  if (c_.camera.perspective()) {
    normal = glm::normalize(glm::cross(cam.ray(0, y).direction, cam.ray(c_.width, y).direction));
    offset = glm::dot(cam.eye(), normal);
  } else {
    normal = cam.up();
    offset = glm::dot(cam.ray(0, y).origin, normal);
  }
  search_.start(normal, offset, 1e-9 * glm::length(c_.mesh.hi - c_.mesh.lo));
  found_.clear();
  found_set_.clear();
  std::int64_t budget = 0;
  while (!heap_.empty() && heap_.front().y <= y) {
    budget += process(pop());
    for (; budget > 0 && !search_.finished(); --budget) consider(search_.step(), y);
    if (search_.finished()) return adopt_rebuilt_slice(y);
  }
}

// A candidate of the rebuild: kept if the scanline cuts it (by the sweep's own rule).
void SliceSweep::consider(std::int64_t t, double y) {
  if (t < 0) return;
  bool above = false, below = false;
  for (std::uint32_t v : c_.mesh.tets[std::size_t(t)]) (vertex_y(v) <= y ? above : below) = true;
  if (above && below) {
    found_set_.set(std::uint32_t(t), 0);
    found_.push_back(std::uint32_t(t));
  }
}

// The rebuilt slice replaces the active set; the events left at or above y
// are dropped (they are the lower vertices of the previous slice's
// tetrahedra and external vertices, not the mesh between the scanlines),
// and the new tetrahedra's lower vertices are queued as an activation would.
void SliceSweep::adopt_rebuilt_slice(double y) {
  ++stats_->slices_rebuilt;
  std::size_t kept = 0;
  for (const ActiveTet& a : active_) {
    if (found_set_.find(a.tet) == TetSlotMap::kNone) {
      slots_.erase(a.tet);  // it ended between the scanlines
    } else {
      slots_.set(a.tet, std::uint32_t(kept));
      active_[kept++] = a;
    }
  }
  active_.resize(kept);
  for (std::uint32_t t : found_) {
    if (slots_.find(t) != TetSlotMap::kNone) continue;
    ++stats_->activations;
    const ActiveTet a = make_active(t);
    insert_active(a);
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t v = c_.mesh.tets[t][std::size_t(i)];
      if (!queued_[v] && a.s[i].y > y) push(v, a.s[i].y, t);
    }
  }
  while (!heap_.empty() && heap_.front().y <= y) pop();
  if (c_.settings.scanline_stats)
    active_edges_ = count_edges_crossing(c_.mesh, active_, y);  // the dropped events were not counted
}

// Returns the tetrahedra it looked at (the lock-step's unit of work).
std::int64_t SliceSweep::process(const Event& e) {
  ++stats_->events;
  const auto& m = c_.mesh;
  const std::uint32_t v = e.vertex;
  const std::vector<std::uint32_t>& star = star_.collect(m, v, e.tet);
  if (c_.settings.scanline_stats) count_edge_events(v, star);
  for (const std::uint32_t t : star) {
    // Not active: v is its topmost vertex (every vertex is an event once, in
    // sweep order, so a tetrahedron that has ended is never met again).
    const std::uint32_t s = slots_.find(t);
    if (s == TetSlotMap::kNone) {
      activate(t);
      continue;
    }
    if (m.tets[t][active_[s].order[3]] == v) {  // its last vertex: it ends
      slots_.erase(t);
      if (s + 1 != active_.size()) {
        active_[s] = active_.back();
        slots_.set(active_[s].tet, s);
      }
      active_.pop_back();
    }
  }
  return std::int64_t(star.size()) + 1;
}

void SliceSweep::activate(std::uint32_t t) {
  ++stats_->activations;
  const auto& tet = c_.mesh.tets[t];
  const ActiveTet a = make_active(t);
  insert_active(a);
  for (int i = 0; i < 4; ++i)
    if (!queued_[tet[std::size_t(i)]]) push(tet[std::size_t(i)], a.s[i].y, t);
}

// Exact active-edge counts for --scanline-stats: v's edges to later
// vertices start here, those to earlier ones end.
void SliceSweep::count_edge_events(std::uint32_t v, const std::vector<std::uint32_t>& star) {
  neighbours_.clear();
  for (const std::uint32_t t : star)
    for (std::uint32_t u : c_.mesh.tets[t])
      if (u != v) neighbours_.push_back(u);
  std::sort(neighbours_.begin(), neighbours_.end());
  neighbours_.erase(std::unique(neighbours_.begin(), neighbours_.end()), neighbours_.end());
  const double vy = screen(v).y;
  for (std::uint32_t u : neighbours_) active_edges_ += before(screen(u).y, u, vy, v) ? -1 : 1;
}

}  // namespace pvr::sweep_detail
