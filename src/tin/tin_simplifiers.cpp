// The three TinSimplifiers: Greedy-Cuts, greedy insertion, and decimation of
// the TIN one of them makes (its start).
#include <chrono>
#include <cstdio>

#include "pvr/core/error.hpp"
#include "pvr/core/stopwatch.hpp"
#include "pvr/tin/greedy_insertion.hpp"
#include "pvr/tin/tin_decimation.hpp"
#include "pvr/tin/tin_simplifier.hpp"

namespace pvr {
namespace {

class GreedyCutsSimplifier : public TinSimplifier {
 public:
  // `one_pass`: a decimation's start, where Greedy-Cuts' one weak pass is enough.
  GreedyCutsSimplifier(const GreedyCutsTuning& tuning, bool one_pass) : tuning_(tuning) {
    if (one_pass) tuning_.keep_smaller_strong = false;
  }

  TinMade make(const HeightField& dem, const TinOptions& level, double, const TriangleSink& emit) override {
    GreedyCutsOptions options;
    static_cast<TinOptions&>(options) = level;
    static_cast<GreedyCutsTuning&>(options) = tuning_;
    const GreedyCutsStats gc = greedy_cuts(dem, options, emit);
    TinMade made;
    made.triangles = gc.triangles;
    made.working_bytes = gc.peak_polygon_bytes;
    made.feasibility = level.feasibility;
    made.stats["peak_polygon_vertices"] = gc.peak_polygon_vertices;
    made.stats["operations"] = {{"ears", gc.ears},
                                {"bites", gc.bites},
                                {"splits", gc.splits},
                                {"edge_splits", gc.edge_splits},
                                {"thin_bites", gc.thin_bites},
                                {"full_searches", gc.full_searches},
                                {"fallbacks", gc.fallbacks},
                                {"fallbacks_over_epsilon_at_grid_points", gc.fallbacks_over_epsilon_at_grid_points},
                                {"made_by_strong_pass", gc.made_by_strong_pass},
                                {"strong_passes", gc.strong_passes},
                                {"other_pass_triangles", gc.other_pass_triangles},
                                {"worst_fallback_deviation", gc.worst_fallback_deviation},
                                {"cut_columns", gc.cut_columns}};
    if (gc.fallbacks > 0 && level.feasibility == Feasibility::Strong) {
      char line[160];
      std::snprintf(line, sizeof line, "strong feasibility took %zu least-deviation ears (worst %g over the surface)",
                    gc.fallbacks, gc.worst_fallback_deviation);
      made.warnings.push_back(line);
    }
    return made;
  }

 private:
  GreedyCutsTuning tuning_;
};

class InsertionSimplifier : public TinSimplifier {
 public:
  TinMade make(const HeightField& dem, const TinOptions& level, double, const TriangleSink& emit) override {
    const GreedyInsertionStats gi = greedy_insertion(dem, level.epsilon, emit);
    TinMade made;
    made.triangles = gi.triangles;
    made.working_bytes = gi.peak_bytes;
    made.feasibility = Feasibility::Weak;  // it measures the error at grid points only
    made.stats["operations"] = {{"insertions", gi.insertions}};
    return made;
  }
};

// The start's TIN collected, then its vertices removed while the level's
// epsilon holds; the time the start took counts against the deadline.
class DecimationSimplifier : public TinSimplifier {
 public:
  DecimationSimplifier(std::unique_ptr<TinSimplifier> start, TinMethod start_method)
      : start_(std::move(start)), start_method_(start_method) {}

  TinMade make(const HeightField& dem, const TinOptions& level, double deadline_seconds,
               const TriangleSink& emit) override {
    const auto begun = std::chrono::steady_clock::now();
    TinDecimationOptions d;
    static_cast<TinOptions&>(d) = level;
    TinDecimator decimator(dem, d);
    TinMade made = start_->make(dem, level, deadline_seconds, decimator.sink());
    const double spent = seconds_since(begun);
    decimator.set_seconds_budget(std::max(0.0, deadline_seconds - spent));
    const TinDecimationStats ds = decimator.run(emit);
    made.triangles = ds.triangles;
    made.vertices = ds.vertices;
    made.working_bytes = std::max(made.working_bytes, ds.peak_bytes);
    made.stats["start"] = kTinMethodNames.name(start_method_);
    made.stats["decimation"] = {{"triangles_before", ds.triangles_before},
                                {"vertices_before", ds.vertices_before},
                                {"removed_vertices", ds.removed},
                                {"flips", ds.flips},
                                {"rounds", ds.rounds},
                                {"seconds", ds.seconds},
                                {"stopped_by_budget", ds.stopped_by_budget},
                                {"polygons_too_large", ds.polygons_too_large},
                                {"peak_bytes", ds.peak_bytes}};
    return made;
  }

 private:
  std::unique_ptr<TinSimplifier> start_;
  TinMethod start_method_;
};

std::unique_ptr<TinSimplifier> make_one(TinMethod method, const TinJob& job, bool as_start) {
  if (method == TinMethod::GreedyCuts) return std::make_unique<GreedyCutsSimplifier>(job.greedy_cuts, as_start);
  return std::make_unique<InsertionSimplifier>();
}

}  // namespace

std::unique_ptr<TinSimplifier> make_tin_simplifier(const TinJob& job, const TinOptions& options) {
  const bool decimate = job.method == TinMethod::Decimation;
  if (job.start == TinMethod::Decimation)
    throw InputError("--start: decimation cannot start from itself (greedy-cuts or insertion)");
  const TinMethod made_by = !decimate   ? job.method
                            : job.start ? *job.start
                            : options.feasibility == Feasibility::Strong || !options.features.empty()
                                ? TinMethod::GreedyCuts
                                : TinMethod::Insertion;
  if (job.start && !decimate) throw InputError("--start needs --method decimation");
  if (made_by == TinMethod::Insertion && !options.features.empty())
    throw InputError("--features needs greedy-cuts (insertion keeps no features)");
  if (made_by == TinMethod::Insertion && decimate && options.feasibility == Feasibility::Strong)
    throw InputError("--feasibility strong needs --start greedy-cuts (insertion makes weakly feasible TINs only)");
  if (!decimate) return make_one(made_by, job, false);
  return std::make_unique<DecimationSimplifier>(make_one(made_by, job, true), made_by);
}

}  // namespace pvr
