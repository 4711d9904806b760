#include "pvr/irregular/sweep_caster.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <mutex>
#include <variant>

#include <omp.h>

#include "pvr/core/error.hpp"
#include "band_planner.hpp"
#include "depth_orders.hpp"
#include "segment_builder.hpp"
#include "slice_sweep.hpp"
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
      : c_(c),
        row_begin_(row_begin),
        row_end_(row_end),
        slices_({c.mesh, c.camera, c.settings, c.width, c.vertex_y, c.tree}, row_begin, first_band),
        segment_builder_(c.mesh, c.width),
        depth_order_(std::in_place_type<IncrementalDepthOrder>, c.settings.order == DepthOrder::Coherent) {
    if (c.settings.order == DepthOrder::Tree) depth_order_.emplace<TreeDepthOrder>();
  }

  void run(Image& image, MeshFrameStats& stats, std::vector<ScanlineStats>* lines) {
    image_ = &image;
    stats_ = &stats;
    lines_ = lines;
    for (int row = row_begin_; row < row_end_; ++row) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::uint64_t events_before = stats.events;
      const double y = MeshCamera::sample_y(row);
      slices_.advance_to(y, row > row_begin_, stats);  // the band's first slice is built, not raced for
      std::vector<ActiveTet>& active = slices_.active();
      segment_builder_.build(active, y, segments_);
      std::visit([&](auto& order) {
        order.sweep_row(segments_, active, c_.width, [&](int pixel, auto&& next) { shade(pixel, row, next); });
      }, depth_order_);
      stats.segments += segments_.size();
      stats.peak_active_tets = std::max<std::uint64_t>(stats.peak_active_tets, active.size());
      stats.peak_queue = std::max<std::uint64_t>(stats.peak_queue, slices_.queued());
      if (lines) {
        lines->push_back({row, active.size(), std::uint64_t(std::max<std::int64_t>(0, slices_.active_edges())), segments_.size(),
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

  std::size_t bytes() const {
    return slices_.bytes() + segments_.capacity() * sizeof(Segment) +
           std::visit([](const auto& order) { return order.bytes(); }, depth_order_);
  }

 private:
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
  SliceSweep slices_;
  SegmentBuilder segment_builder_;
  std::vector<Segment> segments_;
  struct OpenTet {
    std::int32_t tet;
    double w, q;
  };
  std::vector<OpenTet> open_;  // tetrahedra the current ray is inside (one, more at ties)
  DepthOrders depth_order_;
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
