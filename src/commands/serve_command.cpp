// `pvr serve --connect HOST:PORT`: the renderer of a pvrd session (pvrd starts it under mpirun).
#include "pvr/commands/command.hpp"
#include "pvr/net/socket.hpp"
#include "pvr/session/renderer_service.hpp"

namespace pvr {
namespace {

class ServeCommand : public Command {
 public:
  explicit ServeCommand(CLI::App& app)
      : Command(app.add_subcommand("serve", "Serve a pvrd session (pvrd starts this under mpirun)")) {
    subcommand_->add_option("--connect", connect_, "HOST:PORT of the pvrd session to connect back to")->required();
  }

  int run(const CommandLine&) override { return run_renderer_service(parse_endpoint(connect_)); }

 private:
  std::string connect_;
};

}  // namespace

std::unique_ptr<Command> add_serve_command(CLI::App& app) { return std::make_unique<ServeCommand>(app); }

}  // namespace pvr
