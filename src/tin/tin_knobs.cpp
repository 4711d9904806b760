// The knobs of `pvr tin` and of pvrsh's `:s tin` (tin_job.hpp), declared once.
#include "pvr/core/error.hpp"
#include "pvr/tin/tin_job.hpp"

namespace pvr {
namespace {

// "--" on the command line, "-" in sessions: how this front end spells an option.
std::string dashes(const Spelling& sp) { return sp.option.rfind("--", 0) == 0 ? "--" : "-"; }

InputError not_both(const Spelling& sp) {
  const std::string d = dashes(sp);
  return InputError((d == "--" ? "pvr tin needs one of " : "tin needs one of ") + d + "epsilon E or " + d +
                    "hierarchy E1,E2,..., not both");
}

Knob<TinJob> epsilon_knob() {
  Knob<TinJob> k = other_knob<TinJob>({.name = "epsilon",
                                       .help = "Largest vertical error (or --hierarchy)",
                                       .places = kCli | kSession,
                                       .expected = "a non-negative number"});
  k.kind = KnobKind::Real;
  k.set = [expected = k.expected](TinJob& s, const std::string& text, const Spelling& sp) {
    const auto v = parse_finite_real(text);
    if (!v || *v < 0) throw sp.refuse(expected, text);
    if (!s.epsilons.empty()) throw not_both(sp);
    s.epsilons = {*v};
  };
  k.text = [](const TinJob& s) { return s.epsilons.size() == 1 ? format_real(s.epsilons[0]) : std::string(); };
  return k;
}

Knob<TinJob> hierarchy_knob() {
  Knob<TinJob> k = other_knob<TinJob>({.name = "hierarchy",
                                       .help = "Decreasing epsilons E1,E2,...: one TIN each, OUT_e<E>.ext",
                                       .places = kCli | kSession});
  k.set = [](TinJob& s, const std::string& text, const Spelling& sp) {
    std::vector<double> levels = parse_hierarchy(text, sp.option);
    if (!s.epsilons.empty()) throw not_both(sp);
    s.epsilons = std::move(levels);
  };
  k.text = [](const TinJob& s) {
    std::string list;
    for (double e : s.epsilons) {
      if (!list.empty()) list += ',';
      list += format_real(e);
    }
    return list;
  };
  return k;
}

Knob<TinJob> start_knob() {
  Knob<TinJob> k = other_knob<TinJob>(
      {.name = "start",
       .help = "Decimation: the TIN it starts from, insertion or greedy-cuts (default: insertion for "
               "weak, greedy-cuts for strong or --features)",
       .places = kCli | kSession});
  k.kind = KnobKind::Choice;
  k.choices = kTinStartNames.names();
  k.set = [](TinJob& s, const std::string& text, const Spelling& sp) {
    if (!kTinStartNames.contains(text)) throw sp.refuse_choice(kTinStartNames.names(), text);
    s.start = kTinStartNames.parse(text, sp.option);
  };
  k.text = [](const TinJob& s) { return s.start ? kTinMethodNames.name(*s.start) : std::string(); };
  return k;
}

// A command-line flag that turns a switch of the job off (--no-check, --one-pass, --allow-fallbacks).
template <class M>
Knob<TinJob> off_flag(const KnobSpec& spec, M member) {
  Knob<TinJob> k = other_knob<TinJob>(spec);
  k.set = [member](TinJob& s, const std::string&, const Spelling&) { std::invoke(member, s) = false; };
  return k;
}

}  // namespace

const KnobTable<TinJob>& tin_knobs() {
  static const std::string dem_help =
      "DEM file (" + dem_formats().extension_list() + "), gen:KIND:WxH, or raw with --raw";
  static const KnobTable<TinJob> table({
      boolean_knob<TinJob>(
          {.name = "check", .help = "Run the brute-force checker on each level (0 or 1)", .places = kSession},
          &TinJob::check, {"1", "0"}),
      off_flag({.name = "no-check",
                .help = "With --stats: skip the checker (and keeping the triangles), for memory runs",
                .places = kCli,
                .cli_flag = "on"},
               &TinJob::check),
      text_knob<TinJob>(
          {.name = "dem", .help = dem_help.c_str(), .places = kCli | kSession, .required = true, .positional = true},
          &TinJob::dem),
      epsilon_knob(),
      text_knob<TinJob>(
          {.name = "features", .help = "Point and edge features to keep (docs/formats.md)", .places = kCli | kSession},
          &TinJob::features_path),
      choice_knob<TinJob>({.name = "feasibility",
                           .help = "weak: at grid points; strong: on the whole surface",
                           .places = kCli | kSession},
                          &TinJob::feasibility, kFeasibilityNames),
      boolean_knob<TinJob>({.name = "georef",
                            .help = "Write map coordinates instead of column/row",
                            .places = kCli | kSession,
                            .cli_flag = "1"},
                           &TinJob::georef, {"1", "0"}),
      hierarchy_knob(),
      choice_knob<TinJob>(
          {.name = "method",
           .help = "decimation (the smallest TINs: a TIN by --start, then every vertex it can do without "
                   "removed), greedy-cuts, or insertion (the top-down baseline)",
           .places = kCli | kSession},
          &TinJob::method, kTinMethodNames),
      text_knob<TinJob>({.name = "out", .help = "TIN file: .obj, .ply or .off", .places = kCli | kSession},
                        &TinJob::out),
      boolean_knob<TinJob>({.name = "preview",
                            .help = "Each level's preview (the shaded DEM and its TIN) as an image (0 or 1)",
                            .places = kSession},
                           &TinJob::previews, {"1", "0"}),
      text_knob<TinJob>(
          {.name = "raw", .help = "Layout of a raw DEM: WxH:TYPE[:little|big][:nodata=V]", .places = kCli | kSession},
          &TinJob::raw_layout),
      start_knob(),
      real_knob<TinJob>(
          {.name = "time-budget",
           .help = "Decimation: stop removing vertices after this many seconds (each level), keeping what is made",
           .places = kCli | kSession,
           .expected = "a non-negative number of seconds"},
          &TinJob::time_budget_seconds, RealRange{0.0, std::numeric_limits<double>::infinity()}),
      text_knob<TinJob>({.name = "window",
                         .help = "C0,R0,W,H: only this window of the DEM (e.g. Table 1's 120x120)",
                         .places = kCli | kSession},
                        &TinJob::window),
      text_knob<TinJob>(
          {.name = "stats", .help = "Counts, time, memory and the checker's errors as JSON", .places = kCli},
          &TinJob::stats_path),
      text_knob<TinJob>({.name = "png", .help = "Preview: the shaded DEM with the TIN's edges", .places = kCli},
                        &TinJob::png_path),
      text_knob<TinJob>({.name = "write-dem",
                         .help = "Also write the DEM it simplifies (after --window) as an ESRI ASCII grid (.asc)",
                         .places = kCli},
                        &TinJob::dem_out),
      real_knob<TinJob>(
          {.name = "bite-reach",
           .help = "Greedy biting starts this many edge lengths inwards (the dissertation: 1)",
           .places = kCli},
          [](auto& s) -> auto& { return s.greedy_cuts.bite_reach; }, kPositive),
      off_flag(
          {.name = "allow-fallbacks",
           .help = "Strong: one pass, taking least-deviation ears at dead ends (the dissertation's relaxation)",
           .places = kCli,
           .cli_flag = "on"},
          [](auto& s) -> auto& { return s.greedy_cuts.strict_strong; }),
      off_flag(
          {.name = "one-pass",
           .help = "Weak: only the weak pass (faster; by default the strong pass runs too and the smaller TIN is kept)",
           .places = kCli,
           .cli_flag = "on"},
          [](auto& s) -> auto& { return s.greedy_cuts.keep_smaller_strong; }),
      boolean_knob<TinJob>({.name = "quiet", .help = "No summary line", .places = kCli, .cli_flag = "on"},
                           &TinJob::quiet),
  });
  return table;
}

bool tin_knob_is_pvrsh_side(const std::string& name) { return name == "out" || name == "georef"; }

void check_tin_levels(const TinJob& job, bool session) {
  if (!job.epsilons.empty()) return;
  throw InputError(session ? "tin needs one of -epsilon E or -hierarchy E1,E2,..."
                           : "pvr tin needs one of --epsilon E or --hierarchy E1,E2,...");
}

}  // namespace pvr
