#pragma once
// --compositing scanlines: Ma's scheme for leaves that exchange fragments
// (section 5.2). The fragments went to the rank owning their scanlines, not
// their region (RendererRole routes them by FragmentRouting::ByScanline), and
// that rank's merge depth-sorted every fragment on its rows: its image is
// final. This strategy only sends it to the collector, a piece of the band.
#include "pvr/pipeline/compositing_strategy.hpp"
#include "pvr/pipeline/pipeline_context.hpp"

namespace pvr {

class ScanlineCompositing : public CompositingStrategy {
 public:
  ScanlineCompositing(PipelineContext& ctx, int cluster) : ctx_(ctx), cluster_(cluster) {}
  bool accepts_leaf_image() const override { return true; }  // final: sent at once
  void on_leaf_image(std::uint32_t frame, SubImage part) override;
  void on_subimage(const std::vector<std::uint8_t>&) override;
  void on_token(int, int, int) override;
  bool step() override { return false; }
  nlohmann::json report() const override { return nullptr; }  // the merge is the renderer's (its frames' merge_seconds)

 private:
  PipelineContext& ctx_;
  int cluster_;
};

}  // namespace pvr
