#include "pvr/irregular/sweep_caster.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <memory_resource>
#include <mutex>
#include <set>

#include <omp.h>

#include "pvr/core/error.hpp"
#include "pvr/irregular/tet_slot_map.hpp"
#include "band_planner.hpp"
#include "depth_orders.hpp"
#include "segment_builder.hpp"
#include "sweep_types.hpp"

namespace pvr {

double default_unit_length(const TetMesh& mesh) {
  const double diagonal = glm::length(mesh.hi - mesh.lo);
  return diagonal > 0.0 ? diagonal / 100.0 : 1.0;
}

namespace {

using namespace sweep_detail;

struct Context {
  const TetMesh& mesh;
  const MeshProgress& progress;
  std::mutex& progress_mutex;
  std::size_t& rows_done;
  std::size_t rows_total;
  const MeshCamera& camera;
  const MeshRenderSettings& settings;
  const SegmentIntegrator& integrate;
  int width, height;
  const std::vector<double>* vertex_y;  // with several bands: every vertex's screen y (their starts read it)
  const TetBoxTree* tree;               // lock-step only
};

class BandSweep {
 public:
  BandSweep(const Context& c, int row_begin, int row_end, bool first_band)
      : c_(c), row_begin_(row_begin), row_end_(row_end), segment_builder_(c.mesh, c.width), queued_(c.mesh.positions.size(), 0),
        depth_order_(std::in_place_type<IncrementalDepthOrder>, c.settings.order == DepthOrder::Coherent),
        search_(c.tree ? *c.tree : empty_tree()) {
    if (c.settings.order == DepthOrder::Tree) depth_order_.emplace<TreeDepthOrder>();
    if (first_band) {
      seed_external_vertices();
    } else {
      start_at(MeshCamera::sample_y(row_begin));
    }
  }

  ActiveTet make_active(std::uint32_t t) const {
    const auto& tet = c_.mesh.tets[t];
    ActiveTet a{t, {0, 1, 2, 3}, {}, {}};
    for (int i = 0; i < 4; ++i) {
      a.s[i] = screen(tet[std::size_t(i)]);
      a.q[i] = c_.camera.attribute(c_.mesh.scalars[tet[std::size_t(i)]], a.s[i].w);
    }
    // Insertion sort of four by (y, vertex index).
    for (int i = 1; i < 4; ++i)
      for (int j = i; j > 0; --j) {
        const int u = a.order[j - 1], v = a.order[j];
        if (!before(a.s[v].y, tet[std::size_t(v)], a.s[u].y, tet[std::size_t(u)])) break;
        std::swap(a.order[j - 1], a.order[j]);
      }
    return a;
  }

  void run(Image& image, MeshFrameStats& stats, std::vector<ScanlineStats>* lines) {
    image_ = &image;
    stats_ = &stats;
    lines_ = lines;
    for (int row = row_begin_; row < row_end_; ++row) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::uint64_t events_before = stats.events;
      const double y = MeshCamera::sample_y(row);
      if (c_.tree && row > row_begin_) {
        advance_in_lock_step(y);
      } else {
        while (!heap_.empty() && heap_.front().y <= y) process(pop());
      }
      segment_builder_.build(active_, y, segments_);
      std::visit([&](auto& order) {
        order.sweep_row(segments_, active_, c_.width, [&](int pixel, auto&& next) { shade(pixel, row, next); });
      }, depth_order_);
      stats.segments += segments_.size();
      stats.peak_active_tets = std::max<std::uint64_t>(stats.peak_active_tets, active_.size());
      stats.peak_queue = std::max<std::uint64_t>(stats.peak_queue, heap_.size());
      if (lines) {
        lines->push_back({row, active_.size(), std::uint64_t(std::max<std::int64_t>(0, active_edges_)), segments_.size(),
                          stats.events - events_before,
                          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
      }
      if (c_.progress) {
        const std::lock_guard lock(c_.progress_mutex);
        c_.progress(++c_.rows_done, c_.rows_total);
      }
    }
  }

  std::uint64_t comparisons() const {
    return std::visit([](const auto& order) { return order.comparisons(); }, depth_order_);
  }

  static const TetBoxTree& empty_tree() {
    static const TetBoxTree empty{TetMesh{}};
    return empty;
  }

  std::size_t bytes() const {
    return found_set_.bytes() + found_.capacity() * sizeof(std::uint32_t) + slots_.bytes() + queued_.capacity() +
           heap_.capacity() * sizeof(Event) + active_.capacity() * sizeof(ActiveTet) +
           segments_.capacity() * sizeof(Segment) + std::visit([](const auto& order) { return order.bytes(); }, depth_order_);
  }

 private:
  ScreenVertex screen(std::uint32_t v) const { return c_.camera.screen(c_.mesh.positions[v]); }
  double vertex_y(std::uint32_t v) const { return c_.vertex_y ? (*c_.vertex_y)[v] : screen(v).y; }

  void push(std::uint32_t v, double y) {
    queued_[v] = 1;
    heap_.push_back({y, v});
    std::push_heap(heap_.begin(), heap_.end(), LaterEvent{});
  }

  // The dissertation's seeding: a vertex none of whose neighbours precedes it
  // in sweep order lies on the boundary (an interior vertex's star surrounds
  // it), so the external vertices are enough; the rest are fed lazily.
  void seed_external_vertices() {
    for (std::uint32_t v : c_.mesh.external_vertices) push(v, screen(v).y);
  }

  // A band starting below the top: the state after every event at or above y,
  // from one pass over the tetrahedra (those crossing y are active and queue
  // their vertices below it), plus the external vertices below y.
  void start_at(double y) {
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
          if (!queued_[v] && a.s[i].y > y) push(v, a.s[i].y);
        }
      }
    }
    for (std::uint32_t v : c_.mesh.external_vertices)
      if (!queued_[v]) {
        const double vy = vertex_y(v);
        if (vy > y) push(v, vy);
      }
    if (c_.settings.scanline_stats) active_edges_ = count_edges_crossing(y);
  }

  std::int64_t count_edges_crossing(double y) const {
    std::vector<std::uint64_t> edges;
    for (const ActiveTet& a : active_) {
      const auto& t = c_.mesh.tets[a.tet];
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
          const double lo = std::min(a.s[i].y, a.s[j].y), hi = std::max(a.s[i].y, a.s[j].y);
          if (lo <= y && y < hi) {
            const std::uint32_t u = std::min(t[std::size_t(i)], t[std::size_t(j)]), v = std::max(t[std::size_t(i)], t[std::size_t(j)]);
            edges.push_back(std::uint64_t(u) << 32 | v);
          }
        }
    }
    std::sort(edges.begin(), edges.end());
    return std::int64_t(std::unique(edges.begin(), edges.end()) - edges.begin());
  }

  void insert_active(const ActiveTet& a) {
    slots_.set(a.tet, std::uint32_t(active_.size()));
    active_.push_back(a);
  }

  std::uint32_t pop() {
    const std::uint32_t v = heap_.front().vertex;
    std::pop_heap(heap_.begin(), heap_.end(), LaterEvent{});
    heap_.pop_back();
    return v;
  }

  // Lock-step (SliceUpdate::LockStep): one event of the sweep, then as many
  // steps of the slice's rebuild as that event touched tetrahedra, until one
  // of the two reaches the scanline.
  void advance_in_lock_step(double y) {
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
  void consider(std::int64_t t, double y) {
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
  void adopt_rebuilt_slice(double y) {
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
        if (!queued_[v] && a.s[i].y > y) push(v, a.s[i].y);
      }
    }
    while (!heap_.empty() && heap_.front().y <= y) pop();
    if (lines_) active_edges_ = count_edges_crossing(y);  // the dropped events were not counted
  }

  // Returns the tetrahedra it looked at (the lock-step's unit of work).
  std::int64_t process(std::uint32_t v) {
    ++stats_->events;
    const auto& m = c_.mesh;
    if (lines_) count_edge_events(v);
    for (std::uint32_t o = m.vertex_tet_offsets[v]; o < m.vertex_tet_offsets[v + 1]; ++o) {
      const std::uint32_t t = m.vertex_tets[o];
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
    return std::int64_t(m.vertex_tet_offsets[v + 1] - m.vertex_tet_offsets[v]) + 1;
  }

  void activate(std::uint32_t t) {
    ++stats_->activations;
    const auto& tet = c_.mesh.tets[t];
    const ActiveTet a = make_active(t);
    insert_active(a);
    for (int i = 0; i < 4; ++i)
      if (!queued_[tet[std::size_t(i)]]) push(tet[std::size_t(i)], a.s[i].y);
  }

  // Exact active-edge counts for --scanline-stats: v's edges to later
  // vertices start here, those to earlier ones end.
  void count_edge_events(std::uint32_t v) {
    const auto& m = c_.mesh;
    neighbours_.clear();
    for (std::uint32_t o = m.vertex_tet_offsets[v]; o < m.vertex_tet_offsets[v + 1]; ++o)
      for (std::uint32_t u : m.tets[m.vertex_tets[o]])
        if (u != v) neighbours_.push_back(u);
    std::sort(neighbours_.begin(), neighbours_.end());
    neighbours_.erase(std::unique(neighbours_.begin(), neighbours_.end()), neighbours_.end());
    const double vy = screen(v).y;
    for (std::uint32_t u : neighbours_) active_edges_ += before(screen(u).y, u, vy, v) ? -1 : 1;
  }

  // Integrates one pixel's depth-ordered segments, front to back. A ray
  // crosses a (convex) tetrahedron's faces twice, entering and leaving: its
  // first segment opens the tetrahedron and its second closes it, and the
  // stretch between them is integrated. Pairing each tetrahedron's own two
  // segments (rather than neighbours in the list) keeps the stretches right
  // where faces tie in depth: coincident boundary faces of touching pieces,
  // duplicate vertices, rays along faces. Outside any tetrahedron (holes,
  // cavities, between components) nothing is open and nothing is integrated.
  template <class Next>
  void shade(int px_index, int row, Next&& next) {
    const double px = MeshCamera::sample_x(px_index);
    const double secant = c_.camera.secant(px, MeshCamera::sample_y(row));
    Rgba acc;
    bool any = false;
    std::uint64_t intervals = 0;
    open_.clear();
    const Segment* s;
    double w, q;
    const auto cross_into = [&](std::int32_t tet) {
      for (std::size_t k = 0; k < open_.size(); ++k) {
        if (open_[k].tet != tet) continue;
        const OpenTet entry = open_[k];
        open_[k] = open_.back();
        open_.pop_back();
        const double length = c_.camera.length(entry.w, w, secant);
        if (length > 0.0) {
          ++intervals;
          composite_over(acc, c_.integrate(c_.camera.scalar(entry.q, entry.w), c_.camera.scalar(q, w), length));
        }
        return;
      }
      open_.push_back({tet, w, q});
    };
    while (next(s, w, q)) {
      any = true;
      cross_into(s->tet_a);
      if (s->tet_b >= 0) cross_into(s->tet_b);
      if (acc.a >= c_.settings.ert) break;
    }
    stats_->intervals += intervals;
    if (any) ++stats_->pixels_covered;
    if (acc.a > 0.0) image_->at(px_index, row) = Pixel{float(acc.r), float(acc.g), float(acc.b), float(acc.a)};
  }

  const Context& c_;
  int row_begin_, row_end_;
  SegmentBuilder segment_builder_;
  TetSlotMap slots_;  // the active tetrahedra: their places in active_
  std::vector<std::uint8_t> queued_;  // the vertex flag: in the queue or passed
  std::vector<Event> heap_;
  std::vector<ActiveTet> active_;
  std::vector<Segment> segments_;
  std::vector<std::uint32_t> neighbours_;
  struct OpenTet {
    std::int32_t tet;
    double w, q;
  };
  std::vector<OpenTet> open_;  // tetrahedra the current ray is inside (one, more at ties)
  DepthOrders depth_order_;
  std::int64_t active_edges_ = 0;
  PlaneSearch search_;
  std::vector<std::uint32_t> found_;  // lock-step: the rebuild's tetrahedra, and as a set
  TetSlotMap found_set_;
  Image* image_ = nullptr;
  MeshFrameStats* stats_ = nullptr;
  std::vector<ScanlineStats>* lines_ = nullptr;
};

}  // namespace

Image render_mesh_sweep(const TetMesh& mesh, const TransferFunction& tf, const MeshCamera& camera,
                        const MeshRenderSettings& settings, MeshFrameStats* stats_out,
                        const MeshProgress& progress, const TetBoxTree* given_tree) {
  settings.validate();
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  const Camera& cam = camera.camera();
  Image image(cam.width(), cam.height());
  MeshFrameStats stats;
  stats.unit_length = settings.unit_length > 0 ? settings.unit_length : default_unit_length(mesh);
  const auto finish = [&] {
    stats.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    stats.cpu_seconds = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    if (stats_out) *stats_out = std::move(stats);
    return image;
  };
  if (mesh.tets.empty() || !camera.mesh_in_front(mesh)) return finish();
  const auto [row_lo, row_hi] = covered_rows(mesh, camera, cam.height());
  if (row_lo >= row_hi) return finish();

  // A typical stretch for the pre-integration table: the mean edge of a sample of tetrahedra.
  double edge_sum = 0;
  std::size_t edge_count = 0;
  for (std::size_t t = 0; t < mesh.tets.size(); t += std::max<std::size_t>(1, mesh.tets.size() / 1000)) {
    const auto& tet = mesh.tets[t];
    edge_sum += glm::length(mesh.positions[tet[1]] - mesh.positions[tet[0]]);
    ++edge_count;
  }
  const SegmentIntegrator integrate(tf, stats.unit_length, settings.integration, edge_sum / double(edge_count));
  std::mutex progress_mutex;
  std::size_t rows_done = 0;
  const int threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();
  const int rows = row_hi - row_lo;
  std::vector<double> vertex_y;
  const std::vector<int> bounds = threads == 1 ? std::vector<int>{row_lo, row_hi}
                                               : balanced_bands(mesh, camera, row_lo, row_hi, std::min(rows, 3 * threads), threads, vertex_y);
  const int bands = int(bounds.size()) - 1;
  std::unique_ptr<TetBoxTree> own_tree;
  const TetBoxTree* tree = nullptr;
  if (settings.slices == SliceUpdate::LockStep) {
    if (!given_tree) own_tree = std::make_unique<TetBoxTree>(mesh);
    tree = given_tree ? given_tree : own_tree.get();
    stats.box_tree_bytes = tree->bytes();
    // The rebuild classifies tetrahedra by their vertices' screen y: one array for all bands.
    if (vertex_y.empty()) {
      vertex_y.resize(mesh.positions.size());
      for (std::size_t v = 0; v < vertex_y.size(); ++v) vertex_y[v] = camera.screen(mesh.positions[v]).y;
    }
  }
  const Context context{mesh, progress, progress_mutex, rows_done, std::size_t(rows), camera, settings, integrate, cam.width(), cam.height(),
                        vertex_y.empty() ? nullptr : &vertex_y, tree};
  std::vector<std::vector<ScanlineStats>> lines(std::size_t(bands), std::vector<ScanlineStats>{});
  std::mutex merge;
  std::size_t band_bytes = 0;
  std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int b = 0; b < bands; ++b) {
    try {
      const int r0 = bounds[std::size_t(b)], r1 = bounds[std::size_t(b) + 1];
      MeshFrameStats local;
      BandSweep sweep(context, r0, r1, b == 0);
      sweep.run(image, local, settings.scanline_stats ? &lines[std::size_t(b)] : nullptr);
      const std::lock_guard lock(merge);
      stats.events += local.events;
      stats.activations += local.activations;
      stats.segments += local.segments;
      stats.intervals += local.intervals;
      stats.pixels_covered += local.pixels_covered;
      stats.peak_active_tets = std::max(stats.peak_active_tets, local.peak_active_tets);
      stats.peak_queue = std::max(stats.peak_queue, local.peak_queue);
      stats.slices_rebuilt += local.slices_rebuilt;
      stats.depth_comparisons += sweep.comparisons();
      band_bytes = std::max(band_bytes, sweep.bytes());
    } catch (...) {
      const std::lock_guard lock(merge);
      failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  stats.working_bytes = band_bytes * std::size_t(std::min(threads, bands)) + integrate.bytes() + vertex_y.capacity() * sizeof(double);
  for (auto& band : lines) stats.scanlines.insert(stats.scanlines.end(), band.begin(), band.end());
  return finish();
}

}  // namespace pvr
