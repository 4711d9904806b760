#include "pvr/tin/tin_decimation.hpp"

#include <chrono>
#include <cmath>
#include <functional>
#include <queue>
#include <unordered_set>

#include "grid_predicates.hpp"
#include "polygon_triangulation.hpp"
#include "pvr/core/error.hpp"
#include "pvr/core/stopwatch.hpp"
#include "tin_mesh.hpp"
#include "vertical_error.hpp"

namespace pvr {

using tin_detail::P;
using tin_detail::PolygonTriangulation;
using tin_detail::TinMesh;

struct TinDecimator::Impl {
  Impl(const HeightField& d, TinDecimationOptions opt)
      : dem(d), o(std::move(opt)), error(d, o.epsilon, o.feasibility == Feasibility::Strong) {}

  struct Entry {
    double cost;
    int vertex;
    std::uint32_t stamp;
    bool operator>(const Entry& e) const { return cost > e.cost; }
  };

  const HeightField& dem;
  TinDecimationOptions o;
  tin_detail::VerticalError error;
  TinMesh mesh;
  std::vector<char> locked;          // features and their edges' vertices
  std::vector<std::uint32_t> stamp;  // queue entries of an older stamp are stale
  // A neighbour's removal changed the star: the entry's cost is a guess, and is
  // recomputed when it comes up (once, however many neighbours went meanwhile).
  std::vector<char> dirty;
  std::vector<char> queued;           // has a current entry
  std::vector<float> triangle_error;  // per slot, for flips; NaN: not known
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  std::size_t peak_queue = 0;
  TinDecimationStats stats;
  std::chrono::steady_clock::time_point deadline;
  bool has_deadline = false;
  // Scratch, kept to avoid allocating per vertex.
  TinMesh::Star star;
  std::vector<P> polygon;

  bool out_of_time() {
    if (!has_deadline || std::chrono::steady_clock::now() < deadline) return false;
    stats.stopped_by_budget = true;
    return true;
  }

  void lock_features() {
    locked.assign(mesh.vertex_count(), 0);
    std::unordered_set<std::uint64_t> points;
    for (P p : o.features.points) points.insert(grid_point_key(p));
    for (int v = 0; v < mesh.vertex_count(); ++v) {
      const P p = mesh.position(v);
      if (points.count(grid_point_key(p))) locked[v] = 1;
      for (const auto& [a, b] : o.features.edges)
        if (tin_detail::on_segment(a, b, p)) locked[v] = 1;
    }
  }

  bool on_feature_edge(P a, P b) const {
    for (const auto& [p, q] : o.features.edges)
      if (tin_detail::on_segment(p, q, a) && tin_detail::on_segment(p, q, b)) return true;
    return false;
  }

  // The star of v as a polygon, and the best re-triangulation of it without v.
  PolygonTriangulation removal(int v) {
    PolygonTriangulation none;
    if (locked[v] || !mesh.star(v, star)) return none;
    polygon.clear();
    for (int u : star.link) polygon.push_back(mesh.position(u));
    if (star.boundary) {
      // Only from a straight run of the boundary: the domain keeps its outline.
      const P p = mesh.position(v), before = polygon.back(), after = polygon.front();
      if (tin_detail::orientation(before, p, after) != 0) return none;
      if (std::int64_t(p.x - before.x) * (after.x - p.x) + std::int64_t(p.y - before.y) * (after.y - p.y) <= 0)
        return none;
    }
    if (int(polygon.size()) > tin_detail::kMaxTriangulatedPolygon) {
      ++stats.polygons_too_large;
      return none;
    }
    return tin_detail::triangulate_min_max(
        polygon, [&](int i, int j, int k) { return error.triangle(polygon[i], polygon[j], polygon[k]); },
        error.limit());
  }

  void push(double cost, int v) {
    queue.push({cost, v, stamp[v]});
    queued[v] = 1;
    peak_queue = std::max(peak_queue, queue.size());
  }

  void evaluate(int v) {
    ++stamp[v];
    dirty[v] = 0;
    queued[v] = 0;
    const PolygonTriangulation r = removal(v);
    if (r.found()) push(r.worst, v);
  }

  // v's star changed: its entry (or a new one at the back) is re-evaluated when it comes up.
  void mark_dirty(int v) {
    dirty[v] = 1;
    if (!queued[v]) push(error.limit(), v);
  }

  void forget_errors(const std::vector<int>& slots) {
    if (triangle_error.size() < mesh.slot_count()) triangle_error.resize(mesh.slot_count(), NAN);
    for (int t : slots) triangle_error[t] = NAN;
  }

  // Removes the cheapest vertices while any can go; returns how many went.
  std::size_t drain() {
    std::size_t removed = 0;
    std::vector<int> neighbours;
    while (!queue.empty()) {
      const Entry e = queue.top();
      queue.pop();
      if (e.stamp != stamp[e.vertex]) continue;
      if (dirty[e.vertex]) {
        evaluate(e.vertex);
        continue;
      }
      if ((removed & 255) == 0 && out_of_time()) break;
      const PolygonTriangulation r = removal(e.vertex);
      PVR_CHECK(r.found(), "TIN decimation: a vertex's removal no longer fits though its star is unchanged");
      neighbours = star.link;
      forget_errors(mesh.replace_star(star, r.triangles));
      ++stamp[e.vertex];
      queued[e.vertex] = 0;
      ++removed;
      for (int u : neighbours) mark_dirty(u);
    }
    return removed;
  }

  double error_of(int t) {
    if (std::isnan(triangle_error[t]))
      triangle_error[t] = float(error.triangle(mesh.position(mesh.corner(t, 0)), mesh.position(mesh.corner(t, 1)),
                                               mesh.position(mesh.corner(t, 2)), true));
    return triangle_error[t];
  }

  // One sweep of data-dependent flips: an inner edge is flipped when the
  // quadrilateral is strictly convex and the flip lowers the worse of its two
  // triangles' errors. Returns the vertices whose stars changed.
  std::vector<int> flip_round() {
    forget_errors({});
    std::vector<int> touched;
    for (std::size_t t = 0; t < mesh.slot_count(); ++t) {
      if (!mesh.alive(int(t))) continue;
      for (int i = 0; i < 3; ++i) {
        const int h = mesh.across(int(t), i);
        if (h == TinMesh::kNone || h / 3 < int(t)) continue;
        const int u = h / 3, j = h % 3;
        const int ia = mesh.corner(int(t), i), ib = mesh.corner(int(t), (i + 1) % 3),
                  ic = mesh.corner(int(t), (i + 2) % 3);
        const int id = mesh.corner(u, (j + 2) % 3);
        const P a = mesh.position(ia), b = mesh.position(ib), c = mesh.position(ic), d = mesh.position(id);
        if (tin_detail::cross(a, d, c) <= 0 || tin_detail::cross(d, b, c) <= 0) continue;
        if (locked[ia] && locked[ib] && on_feature_edge(a, b)) continue;
        const double now = std::max(error_of(int(t)), error_of(u));
        if (now == 0) continue;
        const double bar = now * (1 - 1e-6);
        const double e1 = error.triangle_up_to(a, d, c, bar);
        if (!(e1 < bar)) continue;
        const double e2 = error.triangle_up_to(d, b, c, bar);
        if (!(e2 < bar)) continue;
        mesh.flip(int(t), i);
        triangle_error[t] = float(e1);
        triangle_error[u] = float(e2);
        ++stats.flips;
        touched.insert(touched.end(), {ia, ib, ic, id});
        break;  // t's corners changed: its other edges wait for the next sweep
      }
    }
    return touched;
  }

  TinDecimationStats run(const TriangleSink& emit) {
    const auto start = std::chrono::steady_clock::now();
    if (std::isfinite(o.seconds_budget)) {
      has_deadline = true;
      deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(o.seconds_budget));
    }
    mesh.link();
    stats.triangles_before = mesh.triangle_count();
    stats.vertices_before = std::size_t(mesh.vertex_count());
    lock_features();
    stamp.assign(mesh.vertex_count(), 0);
    dirty.assign(mesh.vertex_count(), 0);
    queued.assign(mesh.vertex_count(), 0);
    for (int v = 0; v < mesh.vertex_count(); ++v) evaluate(v);
    for (int round = 0; round < o.max_rounds; ++round) {
      ++stats.rounds;
      const std::size_t removed = drain();
      stats.removed += removed;
      if (stats.stopped_by_budget || !o.flips || (removed == 0 && round > 0)) break;
      const std::vector<int> touched = flip_round();
      if (touched.empty() || out_of_time()) break;
      for (int v : touched)
        if (mesh.triangles_at(v) > 0) mark_dirty(v);
    }
    stats.peak_bytes = mesh.memory_bytes() + peak_queue * sizeof(Entry) + locked.capacity() + dirty.capacity() +
                       queued.capacity() + stamp.capacity() * sizeof(std::uint32_t) +
                       triangle_error.capacity() * sizeof(float);
    stats.triangles = mesh.triangle_count();
    stats.vertices = 0;
    for (int v = 0; v < mesh.vertex_count(); ++v) stats.vertices += mesh.triangles_at(v) > 0;
    for (std::size_t t = 0; t < mesh.slot_count(); ++t)
      if (mesh.alive(int(t)))
        emit(mesh.position(mesh.corner(int(t), 0)), mesh.position(mesh.corner(int(t), 1)),
             mesh.position(mesh.corner(int(t), 2)));
    stats.seconds = seconds_since(start);
    return stats;
  }
};

TinDecimator::TinDecimator(const HeightField& dem, TinDecimationOptions options)
    : impl_(std::make_unique<Impl>(dem, std::move(options))) {
  if (!(impl_->o.epsilon >= 0) || !std::isfinite(impl_->o.epsilon))
    throw InputError("epsilon must be a non-negative number, found " + std::to_string(impl_->o.epsilon));
}

TinDecimator::~TinDecimator() = default;

TriangleSink TinDecimator::sink() {
  return [this](P a, P b, P c) { impl_->mesh.add_triangle(a, b, c); };
}

void TinDecimator::set_seconds_budget(double seconds) { impl_->o.seconds_budget = seconds; }

TinDecimationStats TinDecimator::run(const TriangleSink& emit) { return impl_->run(emit); }

Tin decimate_tin(const HeightField& dem, const Tin& tin, const TinDecimationOptions& options,
                 TinDecimationStats* stats) {
  TinDecimator decimator(dem, options);
  const TriangleSink add = decimator.sink();
  for (const auto& t : tin.triangles) add(tin.vertices[t[0]], tin.vertices[t[1]], tin.vertices[t[2]]);
  Tin out;
  const TinDecimationStats s = decimator.run([&](P a, P b, P c) { append_triangle(out, a, b, c); });
  if (stats) *stats = s;
  return out;
}

}  // namespace pvr
