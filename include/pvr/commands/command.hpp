#pragma once
// The subcommands of `pvr` (render, tin, compare, serve, info). Each registers its own
// options on the program's parser and runs once the arguments are parsed; the
// program itself (src/apps/pvr.cpp) only starts MPI, parses, and reports errors.
#include <memory>
#include <vector>

#include <CLI/CLI.hpp>

#include "pvr/pipeline/cluster_layout.hpp"

namespace pvr {

// What the program learned before parsing: the MPI world, and the --cluster/--group
// pairs (taken out of the arguments first: their order matters).
struct CommandLine {
  int world = 1;
  std::vector<ClusterSpec> clusters;
};

class Command {
 public:
  virtual ~Command() = default;
  bool chosen() const { return subcommand_->parsed(); }
  // The exit code: 0, or 1 for a failed comparison. Throws InputError for bad arguments.
  virtual int run(const CommandLine& line) = 0;

 protected:
  explicit Command(CLI::App* subcommand) : subcommand_(subcommand) {}
  CLI::App* subcommand_;
};

std::unique_ptr<Command> add_render_command(CLI::App& app);
std::unique_ptr<Command> add_tin_command(CLI::App& app);
std::unique_ptr<Command> add_compare_command(CLI::App& app);
std::unique_ptr<Command> add_serve_command(CLI::App& app);
std::unique_ptr<Command> add_info_command(CLI::App& app);

}  // namespace pvr
