// `pvr tin`: a DEM simplified into a TIN within a vertical error (Greedy-Cuts,
// decimation, or the greedy-insertion baseline).
#include "pvr/commands/command.hpp"
#include "pvr/core/error.hpp"
#include "pvr/tin/tin_job.hpp"

namespace pvr {
namespace {

class TinCommand : public Command {
 public:
  explicit TinCommand(CLI::App& app)
      : Command(app.add_subcommand("tin", "Simplify a DEM into a TIN within a vertical error (decimation, Greedy-Cuts, insertion)")) {
    subcommand_->add_option("dem", tin_.dem, "DEM file: .asc (ESRI), .dem (USGS), .hgt (SRTM), .tif, or raw with --raw")->required();
    epsilon_option_ = subcommand_->add_option("--epsilon", tin_.options.epsilon, "Largest vertical error (or --hierarchy)");
    subcommand_->add_option("--feasibility", feasibility_, "weak: at grid points; strong: on the whole surface")
        ->check(CLI::IsMember(kFeasibilityNames.names()))->capture_default_str();
    subcommand_->add_option("--raw", tin_.raw_layout, "Layout of a raw DEM: WxH:TYPE[:little|big][:nodata=V]");
    subcommand_->add_option("--out", tin_.out, "TIN file: .obj, .ply or .off");
    subcommand_->add_flag("--georef", tin_.georef, "Write map coordinates instead of column/row");
    subcommand_->add_option("--stats", tin_.stats_path, "Counts, time, memory and the checker's errors as JSON");
    subcommand_->add_option("--method", method_,
                            "decimation (the smallest TINs: a TIN by --start, then every vertex it can do without removed), "
                            "greedy-cuts, or insertion (the top-down baseline)")
        ->check(CLI::IsMember(kTinMethodNames.names()))->capture_default_str();
    subcommand_->add_option("--start", start_, "Decimation: the TIN it starts from, insertion or greedy-cuts "
                                               "(default: insertion for weak, greedy-cuts for strong or --features)")
        ->check(CLI::IsMember(std::vector<std::string>{"insertion", "greedy-cuts"}));
    subcommand_->add_option("--time-budget", tin_.time_budget_seconds,
                            "Decimation: stop removing vertices after this many seconds (each level), keeping what is made");
    subcommand_->add_option("--features", tin_.features_path, "Point and edge features to keep (docs/formats.md)");
    subcommand_->add_option("--hierarchy", hierarchy_, "Decreasing epsilons E1,E2,...: one TIN each, OUT_e<E>.ext");
    subcommand_->add_option("--png", tin_.png_path, "Preview: the shaded DEM with the TIN's edges");
    subcommand_->add_option("--bite-reach", tin_.options.bite_reach,
                        "Greedy biting starts this many edge lengths inwards (the dissertation: 1)")->capture_default_str();
    subcommand_->add_flag("--allow-fallbacks", allow_fallbacks_,
                      "Strong: one pass, taking least-deviation ears at dead ends (the dissertation's relaxation)");
    subcommand_->add_flag("--one-pass", one_pass_, "Weak: only the weak pass (faster; by default the strong pass runs too and the smaller TIN is kept)");
    subcommand_->add_option("--window", tin_.window, "C0,R0,W,H: only this window of the DEM (e.g. Table 1's 120x120)");
    subcommand_->add_option("--write-dem", tin_.dem_out, "Also write the DEM it simplifies (after --window) as an ESRI ASCII grid (.asc)");
    subcommand_->add_flag("--no-check", no_check_, "With --stats: skip the checker (and keeping the triangles), for memory runs");
    subcommand_->add_flag("--quiet", tin_.quiet, "No summary line");
  }

  int run(const CommandLine&) override {
    tin_.options.feasibility = kFeasibilityNames.parse(feasibility_, "--feasibility");
    tin_.method = kTinMethodNames.parse(method_, "--method");
    if (!start_.empty()) tin_.start = kTinMethodNames.parse(start_, "--start");
    if (!(tin_.time_budget_seconds >= 0)) throw InputError("--time-budget must be a non-negative number of seconds");
    tin_.check = !no_check_;
    tin_.options.keep_smaller_strong = !one_pass_;
    tin_.options.strict_strong = !allow_fallbacks_;
    if (hierarchy_.empty() == (epsilon_option_->count() == 0)) {
      throw InputError("pvr tin needs one of --epsilon E or --hierarchy E1,E2,...");
    }
    if (!hierarchy_.empty()) tin_.hierarchy = parse_hierarchy(hierarchy_);
    run_tin_job(tin_);
    return 0;
  }

 private:
  TinJob tin_;
  std::string feasibility_ = "weak", method_ = "decimation", start_, hierarchy_;
  bool one_pass_ = false, allow_fallbacks_ = false, no_check_ = false;
  CLI::Option* epsilon_option_ = nullptr;
};

}  // namespace

std::unique_ptr<Command> add_tin_command(CLI::App& app) { return std::make_unique<TinCommand>(app); }

}  // namespace pvr
