#include "pvr/irregular/sweep/sweep_caster.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <mutex>
#include <optional>
#include <type_traits>
#include <variant>

#include <omp.h>

#include "band_planner.hpp"
#include "depth_orders.hpp"
#include "pvr/core/error.hpp"
#include "row_buckets.hpp"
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
  int width, height;
  const std::vector<ScreenVertex>& screen;  // every vertex's screen position, this frame's
  const TetBoxTree* tree;                   // lock-step only
  const TetRowBuckets* buckets;             // SliceUpdate::Buckets only
};

// render_mesh_sweep's sink: the stretches composited front to back into the
// pixel. They are integrated a batch at a time (SegmentIntegrator's lanes) and
// composited in order; the sweep asks after each crossing whether the ray is
// done, and the batch keeps where each crossing ended, so the ray ends after
// the same crossing as when every stretch was composited at once (a batch's
// stretches past that crossing were built for nothing: at most 8 a ray).
class ImageSink {
 public:
  ImageSink(const SegmentIntegrator& integrate, const MeshCamera& camera, double ert, Image& image)
      : integrate_(integrate), camera_(camera), ert_(ert), image_(image) {}
  void begin_ray(int x, int row, double) {
    x_ = x, row_ = row;
    acc_ = {}, transmission_ = 1.0;
    batch_.size = 0, crossing_ends_ = 0, done_ = false, unused_ = 0;
  }
  void stretch(double w0, double q0, double w1, double q1, double length) {
    const int k = batch_.size++;
    batch_.s_front[k] = camera_.scalar(q0, w0), batch_.s_back[k] = camera_.scalar(q1, w1), batch_.length[k] = length;
  }
  // After each crossing (it closes at most two stretches): whether the ray is done.
  bool crossing_done() {
    if (batch_.size > 0) crossing_ends_ |= 1u << (batch_.size - 1);
    if (batch_.size >= kCompositeAt) composite();
    return done_;
  }
  // Returns how many stretches came after the crossing that ended the ray (left out).
  std::uint64_t end_ray() {
    composite();
    acc_.a = 1.0 - transmission_;
    if (acc_.a > 0.0) image_.at(x_, row_) = Pixel{float(acc_.r), float(acc_.g), float(acc_.b), float(acc_.a)};
    return unused_;
  }

 private:
  void composite() {
    if (!done_ && batch_.size > 0) {
      integrate_(batch_, colours_);
      // Kept as the transmission T (alpha is 1 - T): one product a stretch on the chain, not a sum and a product.
      for (int k = 0; k < batch_.size; ++k) {
        acc_.r += colours_.r[k] * transmission_, acc_.g += colours_.g[k] * transmission_,
            acc_.b += colours_.b[k] * transmission_;
        transmission_ *= 1.0 - colours_.a[k];
        if (((crossing_ends_ >> k) & 1) && 1.0 - transmission_ >= ert_) {
          done_ = true;
          unused_ = std::uint64_t(batch_.size - 1 - k);
          break;
        }
      }
    }
    batch_.size = 0, crossing_ends_ = 0;
  }
  const SegmentIntegrator& integrate_;
  const MeshCamera& camera_;
  double ert_;
  Image& image_;
  Rgba acc_;
  double transmission_ = 1.0;
  // Composited from 8 stretches on (two registers' worth; a crossing adds at most two).
  static constexpr int kCompositeAt = 8;
  static_assert(kCompositeAt + 1 <= StretchBatch::kSize);
  StretchBatch batch_;
  StretchColours colours_;
  std::uint32_t crossing_ends_ = 0;  // bit k: stretch k of the batch is its crossing's last
  bool done_ = false;
  std::uint64_t unused_ = 0;  // this ray's stretches after the crossing that ended it
  int x_ = 0, row_ = 0;
};

// Any other sink, through its virtual interface.
class ForwardingSink {
 public:
  explicit ForwardingSink(StretchSink& sink) : sink_(sink) {}
  void begin_ray(int x, int row, double secant) { sink_.begin_ray(x, row, secant); }
  void stretch(double w0, double q0, double w1, double q1, double length) { sink_.stretch(w0, q0, w1, q1, length); }
  bool crossing_done() { return sink_.ray_done(); }
  std::uint64_t end_ray() {
    sink_.end_ray();
    return 0;
  }

 private:
  StretchSink& sink_;
};

template <class Sink>
class BandSweep {
 public:
  BandSweep(const Context& c, int row_begin, int row_end, bool first_band)
      : c_(c),
        row_begin_(row_begin),
        row_end_(row_end),
        slices_(make_slices(c, row_begin, first_band)),
        segment_builder_(c.mesh, c.width),
        depth_order_(std::in_place_type<IncrementalDepthOrder>, c.settings.order == DepthOrder::Coherent) {
    if (c.settings.order == DepthOrder::Tree) depth_order_.emplace<TreeDepthOrder>();
  }

  void run(Sink& sink, MeshFrameStats& stats, std::vector<ScanlineStats>* lines) {
    sink_ = &sink;
    stats_ = &stats;
    lines_ = lines;
    for (int row = row_begin_; row < row_end_; ++row) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::uint64_t events_before = stats.events;
      const double y = MeshCamera::sample_y(row);
      std::vector<ActiveTet>& active = std::visit(
          [&](auto& slices) -> std::vector<ActiveTet>& {
            if constexpr (std::is_same_v<std::decay_t<decltype(slices)>, SliceSweep>)
              slices.advance_to(y, row > row_begin_, stats);  // the band's first slice is built, not raced for
            else slices.advance_to(row, stats);
            return slices.active();
          },
          slices_);
      segment_builder_.build(active, y, segments_);
      std::visit(
          [&](auto& order) {
            order.sweep_row(segments_, active, c_.width, [&](int pixel, auto&& next) { shade(pixel, row, next); });
          },
          depth_order_);
      stats.segments += segments_.size();
      stats.peak_active_tets = std::max<std::uint64_t>(stats.peak_active_tets, active.size());
      if (const auto* sweep = std::get_if<SliceSweep>(&slices_))
        stats.peak_queue = std::max<std::uint64_t>(stats.peak_queue, sweep->queued());
      if (lines) {
        const std::int64_t edges = std::visit([](const auto& slices) { return slices.active_edges(); }, slices_);
        lines->push_back({row, active.size(), std::uint64_t(std::max<std::int64_t>(0, edges)), segments_.size(),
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
    return std::visit([](const auto& slices) { return slices.bytes(); }, slices_) +
           segments_.capacity() * sizeof(Segment) +
           std::visit([](const auto& order) { return order.bytes(); }, depth_order_);
  }

 private:
  using Slices = std::variant<SliceSweep, BucketSlices>;
  static Slices make_slices(const Context& c, int row_begin, bool first_band) {
    const SliceSource source{c.mesh, c.camera, c.settings, c.width, c.screen, c.tree};
    if (c.buckets) return Slices(std::in_place_type<BucketSlices>, source, *c.buckets);
    return Slices(std::in_place_type<SliceSweep>, source, row_begin, first_band);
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
    Sink& sink = *sink_;
    sink.begin_ray(px_index, row, secant);
    bool any = false;
    std::uint64_t intervals = 0;
    open_.clear();
    const Segment* s;
    double w, q;
    // The stretch inside open_[k]'s tetrahedron, from where the ray entered it to here.
    const auto close = [&](std::size_t k) {
      const double entry_w = open_[k].w, entry_q = open_[k].q;
      const double length = c_.camera.length(entry_w, w, secant);
      if (length > 0.0) {
        ++intervals;
        sink.stretch(entry_w, entry_q, w, q, length);
      }
    };
    const auto remove = [&](std::size_t k) {
      if (k + 1 != open_.size()) open_[k] = open_.back();
      open_.pop_back();
    };
    // The ray crosses face f: each of its tetrahedra is left if open, entered if not.
    const auto cross = [&](const Segment& f) {
      const std::size_t none = open_.size();
      std::size_t ka = none, kb = none;
      for (std::size_t k = 0; k < open_.size(); ++k) {
        if (open_[k].tet == f.tet_a) ka = k;
        else if (open_[k].tet == f.tet_b) kb = k;
      }
      if (f.tet_b < 0) {
        if (ka == none) open_.push_back({f.tet_a, w, q});
        else close(ka), remove(ka);
      } else if ((ka == none) != (kb == none)) {
        // Through an interior face, the common case: the left tetrahedron's
        // record becomes the entered one's, in place. (Removing it and pushing
        // the other copied a record just written by stores of other sizes,
        // which the CPU cannot forward to the copy's wide load: a stall a crossing.)
        const std::size_t k = ka == none ? kb : ka;
        close(k);
        open_[k] = {ka == none ? f.tet_a : f.tet_b, w, q};
      } else if (ka == none) {  // both entered (ties)
        open_.push_back({f.tet_a, w, q});
        open_.push_back({f.tet_b, w, q});
      } else {  // both left (ties), tet_a's stretch first
        close(ka), close(kb);
        remove(std::max(ka, kb)), remove(std::min(ka, kb));
      }
    };
    while (next(s, w, q)) {
      any = true;
      cross(*s);
      if (sink.crossing_done()) break;
    }
    // Stretches a batch held past the crossing that ended the ray were built but not composited: not counted.
    stats_->intervals += intervals - sink.end_ray();
    if (any) ++stats_->pixels_covered;
  }

  const Context& c_;
  int row_begin_, row_end_;
  Slices slices_;
  SegmentBuilder segment_builder_;
  std::vector<Segment> segments_;
  struct OpenTet {
    std::int32_t tet;
    double w, q;
  };
  std::vector<OpenTet> open_;  // tetrahedra the current ray is inside (one, more at ties)
  DepthOrders depth_order_;
  Sink* sink_ = nullptr;
  MeshFrameStats* stats_ = nullptr;
  std::vector<ScanlineStats>* lines_ = nullptr;
};

// The frame's sweep over rows [row_begin, row_end): bands of rows on the
// threads, each band's stretches handed to make_sink(band)'s sink. Returns
// the integrator's bytes to count in the working memory through `extra_bytes`.
template <class MakeSink>
void sweep_frame(const TetMesh& mesh, const MeshCamera& camera, const MeshRenderSettings& settings, int row_begin,
                 int row_end, MeshFrameStats& stats, const MeshProgress& progress, const TetBoxTree* given_tree,
                 std::size_t extra_bytes, MakeSink&& make_sink) {
  const Camera& cam = camera.camera();
  if (mesh.tets.empty() || !camera.mesh_in_front(mesh)) return;
  auto [row_lo, row_hi] = covered_rows(mesh, camera, cam.height());
  const bool from_top = row_begin <= row_lo;  // the first band starts from the external vertices
  row_lo = std::max(row_lo, row_begin), row_hi = std::min(row_hi, row_end);
  if (row_lo >= row_hi) return;
  std::mutex progress_mutex;
  std::size_t rows_done = 0;
  const int threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();
  const int rows = row_hi - row_lo;
  std::vector<ScreenVertex> screen;
  project_vertices(mesh, camera, threads, screen);
  const std::vector<int> bounds =
      threads == 1 ? std::vector<int>{row_lo, row_hi}
                   : balanced_bands(mesh, camera, row_lo, row_hi, std::min(rows, 3 * threads), threads, screen);
  const int bands = int(bounds.size()) - 1;
  std::unique_ptr<TetBoxTree> own_tree;
  const TetBoxTree* tree = nullptr;
  if (settings.slices == SliceUpdate::LockStep) {
    if (!given_tree) own_tree = std::make_unique<TetBoxTree>(mesh);
    tree = given_tree ? given_tree : own_tree.get();
    stats.box_tree_bytes = tree->bytes();
  }
  std::optional<TetRowBuckets> buckets;
  if (settings.slices == SliceUpdate::Buckets) buckets.emplace(mesh, screen, row_lo, row_hi, threads);
  const Context context{mesh,
                        progress,
                        progress_mutex,
                        rows_done,
                        std::size_t(rows),
                        camera,
                        settings,
                        cam.width(),
                        cam.height(),
                        screen,
                        tree,
                        buckets ? &*buckets : nullptr};
  std::vector<std::vector<ScanlineStats>> lines(std::size_t(bands), std::vector<ScanlineStats>{});
  std::mutex merge;
  std::size_t band_bytes = 0;
  std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int b = 0; b < bands; ++b) {
    try {
      const int r0 = bounds[std::size_t(b)], r1 = bounds[std::size_t(b) + 1];
      MeshFrameStats local;
      auto sink = make_sink(b);
      using Sink = std::remove_reference_t<decltype(*sink)>;
      BandSweep<Sink> sweep(context, r0, r1, b == 0 && from_top);
      sweep.run(*sink, local, settings.scanline_stats ? &lines[std::size_t(b)] : nullptr);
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
  stats.working_bytes = band_bytes * std::size_t(std::min(threads, bands)) + extra_bytes +
                        screen.capacity() * sizeof(ScreenVertex) + (buckets ? buckets->bytes() : 0);
  stats.working_bytes_per_thread = band_bytes;
  for (auto& band : lines) stats.scanlines.insert(stats.scanlines.end(), band.begin(), band.end());
}

// Times a frame's work into stats.
template <class Work>
void timed(MeshFrameStats& stats, Work&& work) {
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  work();
  stats.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  stats.cpu_seconds = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
}

}  // namespace

double typical_stretch_length(const TetMesh& mesh) {
  // The mean edge of a sample of tetrahedra.
  double edge_sum = 0;
  std::size_t edge_count = 0;
  for (std::size_t t = 0; t < mesh.tets.size(); t += std::max<std::size_t>(1, mesh.tets.size() / 1000)) {
    const auto& tet = mesh.tets[t];
    edge_sum += glm::length(mesh.positions[tet[1]] - mesh.positions[tet[0]]);
    ++edge_count;
  }
  return edge_count ? edge_sum / double(edge_count) : 1.0;
}

Image render_mesh_sweep(const TetMesh& mesh, const TransferFunction& tf, const MeshCamera& camera,
                        const MeshRenderSettings& settings, MeshFrameStats* stats_out, const MeshProgress& progress,
                        const TetBoxTree* given_tree) {
  settings.validate();
  const Camera& cam = camera.camera();
  Image image(cam.width(), cam.height());
  MeshFrameStats stats;
  stats.unit_length = settings.unit_length > 0 ? settings.unit_length : default_unit_length(mesh);
  timed(stats, [&] {
    if (mesh.tets.empty()) return;
    const SegmentIntegrator integrate(tf, stats.unit_length, settings.integration, typical_stretch_length(mesh));
    sweep_frame(mesh, camera, settings, 0, cam.height(), stats, progress, given_tree, integrate.bytes(),
                [&](int) { return std::make_unique<ImageSink>(integrate, camera, settings.ert, image); });
  });
  if (stats_out) *stats_out = std::move(stats);
  return image;
}

void sweep_mesh_stretches(const TetMesh& mesh, const MeshCamera& camera, const MeshRenderSettings& settings,
                          int row_begin, int row_end,
                          const std::function<std::unique_ptr<StretchSink>(int band)>& make_sink,
                          MeshFrameStats* stats_out, const TetBoxTree* tree) {
  settings.validate();
  MeshFrameStats stats;
  stats.unit_length = settings.unit_length > 0 ? settings.unit_length : default_unit_length(mesh);
  timed(stats, [&] {
    std::vector<std::unique_ptr<StretchSink>> sinks;  // outlive the bands' forwarders
    std::mutex made;
    sweep_frame(mesh, camera, settings, row_begin, row_end, stats, {}, tree, 0, [&](int band) {
      std::unique_ptr<StretchSink> sink = make_sink(band);
      auto forwarding = std::make_unique<ForwardingSink>(*sink);
      const std::lock_guard lock(made);
      sinks.push_back(std::move(sink));
      return forwarding;
    });
  });
  if (stats_out) *stats_out = std::move(stats);
}

}  // namespace pvr
