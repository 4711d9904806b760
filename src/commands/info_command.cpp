// `pvr info FILE`: what a dataset or time series holds (commands/dataset_info).
#include <cstdio>

#include "pvr/commands/command.hpp"
#include "pvr/commands/dataset_info.hpp"

namespace pvr {
namespace {

class InfoCommand : public Command {
 public:
  explicit InfoCommand(CLI::App& app)
      : Command(app.add_subcommand("info", "Print what a dataset holds: kind, dims or cells, arrays, time steps")) {
    subcommand_->add_option("dataset", dataset_, "A volume, a mesh or a time series, as pvr render names it")
        ->required();
    subcommand_->add_flag("--json", json_, "The description as JSON");
  }

  int run(const CommandLine&) override {
    const nlohmann::json info = dataset_info(dataset_);
    const std::string text = json_ ? info.dump(2) + "\n" : dataset_info_text(info);
    std::fputs(text.c_str(), stdout);
    return 0;
  }

 private:
  std::string dataset_;
  bool json_ = false;
};

}  // namespace

std::unique_ptr<Command> add_info_command(CLI::App& app) { return std::make_unique<InfoCommand>(app); }

}  // namespace pvr
