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

namespace pvr {

double default_unit_length(const TetMesh& mesh) {
  const double diagonal = glm::length(mesh.hi - mesh.lo);
  return diagonal > 0.0 ? diagonal / 100.0 : 1.0;
}

namespace {

// Sweep order: screen y, then vertex index (the computational tie-break).
struct Event {
  double y;
  std::uint32_t vertex;
};
bool before(double ya, std::uint32_t va, double yb, std::uint32_t vb) { return ya < yb || (ya == yb && va < vb); }
struct LaterEvent {  // makes std::push_heap a min-heap
  bool operator()(const Event& a, const Event& b) const { return before(b.y, b.vertex, a.y, a.vertex); }
};

constexpr std::uint32_t kNoPlace = 0xffffffffu;

// An active tetrahedron keeps its vertices' screen coordinates and scalar
// attributes (only the active ones have a transformed copy), and their sweep order.
struct ActiveTet {
  std::uint32_t tet;
  std::uint8_t order[4];  // local vertex indices in sweep order; order[3] is the last
  ScreenVertex s[4];
  double q[4];            // the scalar's screen attribute (MeshCamera::attribute)
  std::uint32_t place[4] = {kNoPlace, kNoPlace, kNoPlace, kNoPlace};  // DepthOrder::Coherent: face k's place on the last scanline
};

// Local edges (i, j), i < j, numbered 0..5; and a face's edges (faces as kFaceVertices).
constexpr int kEdgeIndex[4][4] = {{-1, 0, 1, 2}, {0, -1, 3, 4}, {1, 3, -1, 5}, {2, 4, 5, -1}};
constexpr int kEdgeEnds[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

// A face's slice on the current scanline: (x, w, q) at both ends, x0 < x1.
struct Segment {
  double x0, w0, q0, x1, slope_w, slope_q;  // the far end is x1 along the slopes
  std::int32_t tet_a, tet_b;  // the face's tetrahedra (tet_b -1 on the boundary)
  std::uint32_t face;         // 4 tet + k: the last tie-break
  int first, last;            // pixels covered, first..last
  std::uint32_t slot;         // its tetrahedron's place in the active list (fixed during a scanline), and face
  std::uint8_t k;
  double w(double px) const { return px == x0 ? w0 : w0 + (px - x0) * slope_w; }
  double q(double px) const { return px == x0 ? q0 : q0 + (px - x0) * slope_q; }
};

// Depth order of two segments covering the same pixel. Faces of a valid mesh
// do not cross, so the order is the same all along the x-range both cover;
// it is decided in the middle of that range, away from the end points they
// may share (where their depths tie or round either way: comparing there by
// slope would need to know whether the point starts or ends them). Faces in
// one plane fall back to the face number, a consistent computational order.
bool in_front(const Segment& a, const Segment& b) {
  const double middle = 0.5 * (std::max(a.x0, b.x0) + std::min(a.x1, b.x1));
  const double wa = a.w0 + (middle - a.x0) * a.slope_w, wb = b.w0 + (middle - b.x0) * b.slope_w;
  if (wa != wb) return wa < wb;
  return a.face < b.face;
}

struct Crossing {
  double x, w, q;
};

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

constexpr int kFaceVertices[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

class BandSweep {
 public:
  BandSweep(const Context& c, int row_begin, int row_end, bool first_band)
      : c_(c), row_begin_(row_begin), row_end_(row_end), queued_(c.mesh.positions.size(), 0), tree_(TreeLess{this}, &pool_),
        search_(c.tree ? *c.tree : empty_tree()) {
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
      build_segments(y);
      if (c_.settings.order == DepthOrder::Tree) {
        sweep_row_tree(row, y);
      } else {
        sweep_row_incremental(row, y);
      }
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

  std::uint64_t comparisons() const { return comparisons_; }

  static const TetBoxTree& empty_tree() {
    static const TetBoxTree empty{TetMesh{}};
    return empty;
  }

  std::size_t bytes() const {
    return found_set_.bytes() + found_.capacity() * sizeof(std::uint32_t) + slots_.bytes() + queued_.capacity() +
           heap_.capacity() * sizeof(Event) + active_.capacity() * sizeof(ActiveTet) +
           segments_.capacity() * sizeof(Segment) + (live_.capacity() + merged_.capacity() + fresh_.capacity()) * sizeof(Live) +
           order_.capacity() * sizeof(std::uint32_t) + where_.capacity() * sizeof(Tree::iterator) +
           tree_.size() * 48;  // red-black nodes
  }

 private:
  struct TreeLess {
    const BandSweep* sweep;
    bool operator()(std::uint32_t a, std::uint32_t b) const {
      const Segment& sa = sweep->segments_[a];
      const Segment& sb = sweep->segments_[b];
      ++sweep->comparisons_;
      return in_front(sa, sb);
    }
  };
  using Tree = std::pmr::set<std::uint32_t, TreeLess>;
  struct Live {
    std::uint32_t segment;
    int last;  // its last pixel, kept here so dropping ended segments reads no Segment
  };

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

  // The scanline cuts a tetrahedron's edges from its vertices at or above y
  // to those below (3 or 4 of them). Each crossing is computed from the
  // edge's upper end, so every face and tetrahedron sharing the edge gets the
  // same bits, and neighbouring segments meet exactly.
  void build_segments(double y) {
    segments_.clear();
    const auto& m = c_.mesh;
    for (std::uint32_t slot = 0; slot < active_.size(); ++slot) {
      const ActiveTet& a = active_[slot];
      int above = 0;
      for (int i = 0; i < 4; ++i) above |= (a.s[i].y <= y) << i;
      Crossing edge[6];
      for (int e = 0; e < 6; ++e) {
        int i = kEdgeEnds[e][0], j = kEdgeEnds[e][1];
        if (((above >> i) & 1) == ((above >> j) & 1)) continue;
        if (!((above >> i) & 1)) std::swap(i, j);
        const ScreenVertex& p = a.s[i];
        const ScreenVertex& r = a.s[j];
        const double f = (y - p.y) / (r.y - p.y);
        edge[e] = {p.x + f * (r.x - p.x), p.w + f * (r.w - p.w), a.q[i] + f * (a.q[j] - a.q[i])};
      }
      for (int k = 0; k < 4; ++k) {
        const std::int32_t n = m.neighbours[a.tet][std::size_t(k)];
        if (n >= 0 && std::uint32_t(n) < a.tet) continue;  // the face is the smaller tetrahedron's
        const int* f = kFaceVertices[k];
        const int face_above = ((above >> f[0]) & 1) + ((above >> f[1]) & 1) + ((above >> f[2]) & 1);
        if (face_above == 0 || face_above == 3) continue;
        Crossing ends[2];
        int found = 0;
        for (const auto& [i, j] : {std::pair{f[0], f[1]}, {f[0], f[2]}, {f[1], f[2]}})
          if (((above >> i) & 1) != ((above >> j) & 1)) ends[found++] = edge[kEdgeIndex[i][j]];
        if (ends[1].x < ends[0].x) std::swap(ends[0], ends[1]);
        const Crossing& p = ends[0];
        const Crossing& r = ends[1];
        if (!(p.x < r.x)) continue;  // parallel to the rays: covers no pixel centre
        // Pixels i with p.x <= sample_x(i) < r.x, clipped to the image.
        const int i0 = first_sample_at_or_after(p.x), i1 = first_sample_at_or_after(r.x) - 1;
        if (i0 > i1) continue;
        const double dx = r.x - p.x;
        segments_.push_back({p.x, p.w, p.q, r.x, (r.w - p.w) / dx, (r.q - p.q) / dx, std::int32_t(a.tet), n,
                             a.tet * 4 + std::uint32_t(k), i0, i1, slot, std::uint8_t(k)});
      }
    }
  }

  // The first pixel i in 0..width whose sample_x(i) >= x (width: none).
  int first_sample_at_or_after(double x) const {
    const double guess = std::ceil(std::clamp(x - MeshCamera::sample_x(0), -1.0, double(c_.width)));
    int i = std::max(0, int(guess));
    while (i > 0 && MeshCamera::sample_x(i - 1) >= x) --i;  // the same expression as the pixels use
    while (i < c_.width && MeshCamera::sample_x(i) < x) ++i;
    return i;
  }

  // lower_bound in [from, end) searched outwards from a guess (an offset from
  // `from`; negative: none), in O(log distance) comparisons.
  template <class Less>
  static std::vector<Live>::iterator gallop(std::vector<Live>::iterator from, std::vector<Live>::iterator end, const Live& f,
                                            std::ptrdiff_t guess, Less&& less) {
    if (guess < 0) return std::lower_bound(from, end, f, less);
    const std::ptrdiff_t size = end - from;
    const std::ptrdiff_t at = std::min(guess, size);
    std::ptrdiff_t lo, hi, step = 1;
    if (at < size && less(from[at], f)) {  // the place is right of `at`
      lo = at + 1;
      while (lo + step - 1 < size && less(from[lo + step - 1], f)) lo += step, step *= 2;
      hi = std::min(size, lo + step - 1);
    } else {  // at `at` or left of it
      hi = at;
      while (hi - step >= 0 && !less(from[hi - step], f)) hi -= step, step *= 2;
      lo = std::max<std::ptrdiff_t>(0, hi - step + 1);
    }
    return std::lower_bound(from + lo, from + hi, f, less);
  }

  // Segments by a pixel of theirs (Segment::first or ::last), a counting sort:
  // pixel i's are order[bucket[i - lo] .. bucket[i - lo + 1]).
  void bucket_by(int Segment::*pixel, int lo, int hi, std::vector<std::uint32_t>& bucket, std::vector<std::uint32_t>& order) {
    bucket.assign(std::size_t(hi - lo + 2), 0);
    for (const Segment& s : segments_) ++bucket[std::size_t(s.*pixel - lo + 1)];
    for (std::size_t i = 1; i < bucket.size(); ++i) bucket[i] += bucket[i - 1];
    order.resize(segments_.size());
    fill_ = bucket;
    for (std::uint32_t s = 0; s < segments_.size(); ++s) order[fill_[std::size_t(segments_[s].*pixel - lo)]++] = s;
  }

  // The pixels the scanline's segments cover, lo..hi, with the segments bucketed by their first.
  std::pair<int, int> bucket_by_first_pixel() {
    int lo = c_.width, hi = -1;
    for (const Segment& s : segments_) lo = std::min(lo, s.first), hi = std::max(hi, s.last);
    bucket_by(&Segment::first, lo, hi, bucket_, order_);
    return {lo, hi};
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

  // The 2-D sweep with the previous pixel's depth order kept: segments that
  // end are dropped, those that start are sorted and placed by binary search
  // (segments do not cross, so the survivors keep their order). Depths and
  // attributes are evaluated only for the segments a ray reaches before it
  // is terminated.
  void sweep_row_incremental(int row, double /*y*/) {
    live_.clear();
    if (segments_.empty()) return;
    const auto [lo, hi] = bucket_by_first_pixel();
    const auto less = [&](const Live& a, const Live& b) {
      ++comparisons_;
      return in_front(segments_[a.segment], segments_[b.segment]);
    };
    const bool coherent = c_.settings.order == DepthOrder::Coherent;
    for (int i = lo; i <= hi; ++i) {
      const double px = MeshCamera::sample_x(i);
      std::size_t kept = 0;
      for (const Live& e : live_)
        if (e.last >= i) live_[kept++] = e;
      live_.resize(kept);
      const std::uint32_t b0 = bucket_[std::size_t(i - lo)], b1 = bucket_[std::size_t(i - lo + 1)];
      if (b1 > b0) {
        fresh_.clear();
        for (std::uint32_t k = b0; k < b1; ++k) fresh_.push_back({order_[k], segments_[order_[k]].last});
        std::sort(fresh_.begin(), fresh_.end(), less);
        merged_.clear();
        auto from = live_.begin();
        for (const Live& f : fresh_) {
          const Segment& fs = segments_[f.segment];
          std::uint32_t& place = active_[fs.slot].place[fs.k];
          // The place last scanline, in this scanline's list: merged_ holds what precedes `from`.
          const std::ptrdiff_t guess =
              place == kNoPlace ? -1 : std::max<std::ptrdiff_t>(0, std::ptrdiff_t(place) - std::ptrdiff_t(merged_.size()));
          const auto at = coherent ? gallop(from, live_.end(), f, guess, less) : std::lower_bound(from, live_.end(), f, less);
          merged_.insert(merged_.end(), from, at);
          if (coherent) place = std::uint32_t(merged_.size());
          merged_.push_back(f);
          from = at;
        }
        merged_.insert(merged_.end(), from, live_.end());
        live_.swap(merged_);
      }
      if (live_.empty()) continue;
      std::size_t k = 0;
      shade(i, row, [&](const Segment*& s, double& w, double& q) {
        if (k == live_.size()) return false;
        s = &segments_[live_[k++].segment];
        w = s->w(px);
        q = s->q(px);
        return true;
      });
    }
  }

  void sweep_row_tree(int row, double /*y*/) {
    tree_.clear();
    if (segments_.empty()) return;
    const auto [lo, hi] = bucket_by_first_pixel();
    bucket_by(&Segment::last, lo, hi, ends_bucket_, ends_);  // removals after their last pixel
    where_.resize(segments_.size());
    for (int i = lo; i <= hi; ++i) {
      px_ = MeshCamera::sample_x(i);
      for (std::uint32_t k = bucket_[std::size_t(i - lo)]; k < bucket_[std::size_t(i - lo + 1)]; ++k)
        where_[order_[k]] = tree_.insert(order_[k]).first;
      if (!tree_.empty()) {
        auto it = tree_.begin();
        shade(i, row, [&](const Segment*& s, double& w, double& q) {
          if (it == tree_.end()) return false;
          s = &segments_[*it];
          w = s->w(px_);
          q = s->q(px_);
          ++it;
          return true;
        });
      }
      for (std::uint32_t k = ends_bucket_[std::size_t(i - lo)]; k < ends_bucket_[std::size_t(i - lo + 1)]; ++k)
        tree_.erase(where_[ends_[k]]);
    }
  }

  const Context& c_;
  int row_begin_, row_end_;
  TetSlotMap slots_;  // the active tetrahedra: their places in active_
  std::vector<std::uint8_t> queued_;  // the vertex flag: in the queue or passed
  std::vector<Event> heap_;
  std::vector<ActiveTet> active_;
  std::vector<Segment> segments_;
  std::vector<std::uint32_t> order_, bucket_, fill_, ends_, ends_bucket_, neighbours_;
  std::vector<Live> live_, fresh_, merged_;
  struct OpenTet {
    std::int32_t tet;
    double w, q;
  };
  std::vector<OpenTet> open_;  // tetrahedra the current ray is inside (one, more at ties)
  std::pmr::unsynchronized_pool_resource pool_;
  Tree tree_;
  std::vector<Tree::iterator> where_;
  double px_ = 0;
  std::int64_t active_edges_ = 0;
  mutable std::uint64_t comparisons_ = 0;
  PlaneSearch search_;
  std::vector<std::uint32_t> found_;  // lock-step: the rebuild's tetrahedra, and as a set
  TetSlotMap found_set_;
  Image* image_ = nullptr;
  MeshFrameStats* stats_ = nullptr;
  std::vector<ScanlineStats>* lines_ = nullptr;
};

// Rows [lo, hi) that the mesh's screen box can reach.
std::pair<int, int> covered_rows(const TetMesh& mesh, const MeshCamera& camera, int height) {
  double ymin = INFINITY, ymax = -INFINITY;
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 p{(c & 1) ? mesh.hi.x : mesh.lo.x, (c & 2) ? mesh.hi.y : mesh.lo.y, (c & 4) ? mesh.hi.z : mesh.lo.z};
    if (camera.perspective() && !(camera.camera_depth(p) > 0.0)) return {0, height};
    const double y = camera.screen(p).y;
    ymin = std::min(ymin, y), ymax = std::max(ymax, y);
  }
  const int lo = int(std::clamp(std::floor(ymin - 0.5), 0.0, double(height)));
  const int hi = int(std::clamp(std::ceil(ymax + 0.5), 0.0, double(height)));
  return {lo, hi};
}

// Bands of rows of about equal work for the threads. The work of a row is
// estimated from the vertices whose events fall in it and the tetrahedra
// crossing it, each by its width in pixels (calibrated on the Blunt Fin: about
// 0.6 us per event, 0.06 us per tetrahedron and row for its segments and 0.01
// us per pixel it covers); one parallel pass over the vertices' screen
// positions, whose y the bands' starts then read instead of projecting again.
std::vector<int> balanced_bands(const TetMesh& mesh, const MeshCamera& camera, int row_lo, int row_hi, int bands, int threads,
                                std::vector<double>& vertex_y) {
  const std::size_t nv = mesh.positions.size();
  vertex_y.resize(nv);
  std::vector<double> vertex_x(nv);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t v = 0; v < nv; ++v) {
    const ScreenVertex s = camera.screen(mesh.positions[v]);
    vertex_x[v] = s.x, vertex_y[v] = s.y;
  }
  const double width = camera.camera().width();
  const int rows = row_hi - row_lo;
  // Row r's scanline is sample_y(r); a y range [lo, hi) holds rows ceil(lo - sample_y(0)) .. ceil(hi - sample_y(0)) - 1.
  const auto row_at = [&](double y) {
    return int(std::clamp(std::ceil(y - MeshCamera::sample_y(0)), double(row_lo), double(row_hi))) - row_lo;
  };
  std::vector<double> cost(std::size_t(rows) + 1, 0.0);
  std::vector<std::vector<double>> partial(std::size_t(threads), std::vector<double>(std::size_t(rows) + 1, 0.0));
#pragma omp parallel num_threads(threads)
  {
    std::vector<double>& d = partial[std::size_t(omp_get_thread_num())];
#pragma omp for schedule(static)
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
      double lo = INFINITY, hi = -INFINITY, left = INFINITY, right = -INFINITY;
      for (std::uint32_t v : mesh.tets[t]) {
        lo = std::min(lo, vertex_y[v]), hi = std::max(hi, vertex_y[v]);
        left = std::min(left, vertex_x[v]), right = std::max(right, vertex_x[v]);
      }
      const double pixels = std::clamp(std::min(right, width) - std::max(left, 0.0), 0.0, width);
      const double work = 0.06 + 0.01 * pixels;
      d[std::size_t(row_at(lo))] += work;  // a difference array: + where it starts, - where it ends
      d[std::size_t(row_at(hi))] -= work;
    }
#pragma omp for schedule(static)
    for (std::size_t v = 0; v < nv; ++v) {
      const std::size_t r = std::size_t(row_at(vertex_y[v]));
      d[r] += 0.6;  // an event: counted in its row, undone in the next
      d[std::min(r + 1, std::size_t(rows))] -= 0.6;
    }
  }
  for (const auto& d : partial)
    for (std::size_t r = 0; r <= std::size_t(rows); ++r) cost[r] += d[r];
  for (std::size_t r = 1; r <= std::size_t(rows); ++r) cost[r] += cost[r - 1];  // per-row cost
  double total = 0;
  for (int r = 0; r < rows; ++r) total += std::max(0.0, cost[std::size_t(r)]) + 1e-3;  // + a little per row (pixels)
  std::vector<int> bounds{row_lo};
  double sum = 0;
  for (int r = 0; r < rows && int(bounds.size()) < bands; ++r) {
    sum += std::max(0.0, cost[std::size_t(r)]) + 1e-3;
    if (sum >= total * double(bounds.size()) / bands && row_lo + r + 1 > bounds.back()) bounds.push_back(row_lo + r + 1);
  }
  if (bounds.back() != row_hi) bounds.push_back(row_hi);
  return bounds;
}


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
