// `pvr tin`: a DEM simplified into a TIN within a vertical error (Greedy-Cuts,
// decimation, or the greedy-insertion baseline); the options are tin_knobs()'.
#include "pvr/commands/command.hpp"
#include "pvr/commands/knob_options.hpp"
#include "pvr/tin/tin_job.hpp"

namespace pvr {
namespace {

class TinCommand : public Command {
 public:
  explicit TinCommand(CLI::App& app)
      : Command(app.add_subcommand(
            "tin", "Simplify a DEM into a TIN within a vertical error (decimation, Greedy-Cuts, insertion)")),
        options_(subcommand_) {
    options_.add(tin_knobs());
  }

  int run(const CommandLine&) override {
    TinJob job;
    options_.apply(tin_knobs(), job);
    run_tin_job(job);
    return 0;
  }

 private:
  KnobOptions options_;
};

}  // namespace

std::unique_ptr<Command> add_tin_command(CLI::App& app) { return std::make_unique<TinCommand>(app); }

}  // namespace pvr
