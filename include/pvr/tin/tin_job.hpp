#pragma once
// `pvr tin`: DEM in, TIN out (decimation, Greedy-Cuts or the greedy-insertion baseline),
// checked by the brute-force checker when statistics are asked for; one TIN
// per epsilon of a hierarchy, each written as it is made.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "pvr/core/image.hpp"
#include "pvr/core/knob_table.hpp"
#include "pvr/io/height_field.hpp"
#include "pvr/tin/greedy_cuts.hpp"
#include "pvr/tin/tin_options.hpp"

namespace pvr {

// decimation: a TIN made by another method (its start), then decimated
// (tin_decimation.hpp); the default, for it makes the smallest TINs.
enum class TinMethod { GreedyCuts, Insertion, Decimation };
inline constexpr EnumNames<TinMethod, 3> kTinMethodNames{"method",
                                                         {{{TinMethod::GreedyCuts, "greedy-cuts"},
                                                           {TinMethod::Insertion, "insertion"},
                                                           {TinMethod::Decimation, "decimation"}}}};
// What decimation may start from.
inline constexpr EnumNames<TinMethod, 2> kTinStartNames{
    "start", {{{TinMethod::GreedyCuts, "greedy-cuts"}, {TinMethod::Insertion, "insertion"}}}};

struct TinJob {
  std::string dem;            // .asc, .dem, .hgt, .tif, gen:..., or raw with raw_layout
  std::string raw_layout;     // "WxH:TYPE[:little|big][:nodata=V]" for raw files
  std::string window;         // "C0,R0,W,H": simplify only this part of the DEM
  std::string out;            // .obj, .ply or .off (empty: no file)
  std::string dem_out;        // the DEM simplified (after the window) as an ESRI ASCII grid
  std::string stats_path;     // JSON
  std::string png_path;       // preview: the shaded DEM with the TIN's edges
  std::string features_path;  // point and edge features (docs/formats.md)
  // One TIN each, decreasing: --epsilon E (one), or --hierarchy E1,E2,...
  std::vector<double> epsilons;
  Feasibility feasibility = Feasibility::Weak;
  TinMethod method = TinMethod::Decimation;
  // Decimation's start; by default insertion for weak feasibility, Greedy-Cuts
  // for strong or with features (insertion keeps neither).
  std::optional<TinMethod> start;
  // Decimation stops once the level has taken this long (its TIN is valid at
  // every step): the smallest TIN within a time budget.
  double time_budget_seconds = std::numeric_limits<double>::infinity();
  GreedyCutsTuning greedy_cuts;
  bool check = true;  // with --stats: run the checker (keeps the triangles)
  bool georef = false;
  bool quiet = false;
  bool previews = false;  // sessions: each level's preview streamed as an image (TinStream::preview)
};

// The knobs, in the order pvrsh lists them: check (sessions: 0|1; the command
// line's --no-check), dem (the command line's positional argument), epsilon,
// features, feasibility, georef and out (in sessions pvrsh's own: it writes the
// file), hierarchy, method, preview (sessions only), raw, start, time-budget,
// window, and the command line's stats, png, write-dem, bite-reach,
// allow-fallbacks, one-pass and quiet.
const KnobTable<TinJob>& tin_knobs();
// Knobs of tin_knobs() that pvrsh takes itself: the TIN is written where pvrsh runs.
bool tin_knob_is_pvrsh_side(const std::string& name);

// Throws InputError unless the job has its epsilons (one of epsilon or
// hierarchy), in the spelling of the command line or of sessions.
void check_tin_levels(const TinJob& job, bool session);

// "E1,E2,..." strictly decreasing, each >= 0; throws InputError naming `option`.
std::vector<double> parse_hierarchy(const std::string& list, const std::string& option = "--hierarchy");

// For level `eps` of a hierarchy: "out.obj" -> "out_e<eps>.obj".
std::string hierarchy_path(const std::string& path, double eps);

// Where a job's TINs go besides its own files: pvrd streams them to pvrsh.
// Each level: begin, its triangles as they are emitted, then its statistics
// (the JSON `--stats` writes, the checker's verdict included unless !job.check).
class TinStream {
 public:
  virtual ~TinStream() = default;
  virtual void begin(const HeightField& dem, double epsilon, std::size_t level) = 0;
  virtual void triangle(glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) = 0;
  virtual void end(const std::string& stats_json) = 0;
  // The level's preview (the shaded DEM with the TIN's edges), before end(), when wanted.
  virtual bool wants_preview() const { return false; }
  virtual void preview(const Image&) {}
};

// Returns the number of triangles (of the last level). Throws InputError for bad input.
std::size_t run_tin_job(const TinJob& job, TinStream* stream = nullptr);

}  // namespace pvr
