// `pvr compare A B`: two images as 8-bit RGB, through OpenImageIO; exit 1 past --max-abs.
#include <cstdio>

#include "pvr/commands/command.hpp"
#include "pvr/io/image_io.hpp"

namespace pvr {
namespace {

class CompareCommand : public Command {
 public:
  explicit CompareCommand(CLI::App& app)
      : Command(app.add_subcommand("compare", "Compare two images as 8-bit RGB (OpenImageIO)")) {
    subcommand_->add_option("a", image_a_, "First image")->required();
    subcommand_->add_option("b", image_b_, "Second image")->required();
    subcommand_->add_option("--max-abs", max_abs_, "Fail (exit 1) if any channel differs by more than this (0..1)");
  }

  int run(const CommandLine&) override {
    const ImageDifference d = compare_rgb8(read_image(image_a_), read_image(image_b_));
    std::printf("max_abs %.6f (%.2f/255) rms %.6f psnr %.2f dB\n", d.max_abs, d.max_abs * 255, d.rms, d.psnr);
    return max_abs_ >= 0 && d.max_abs > max_abs_ ? 1 : 0;
  }

 private:
  std::string image_a_, image_b_;
  double max_abs_ = -1;
};

}  // namespace

std::unique_ptr<Command> add_compare_command(CLI::App& app) { return std::make_unique<CompareCommand>(app); }

}  // namespace pvr
