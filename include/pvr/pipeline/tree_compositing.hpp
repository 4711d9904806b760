#pragma once
// --compositing tree (section 3.3): a rendering cluster's compositing tree has
// the shape of its BSP tree. Each leaf's renderer sends its sub-image to the
// rank hosting its parent node; internal nodes are dealt breadth-first onto a
// compositing cluster (virtualisation) or sit on the collector; each node
// composites its children's sub-images of the oldest frame front to back and
// sends the result up. Tokens bound what a child may send ahead of its parent.
#include <array>
#include <deque>
#include <map>
#include <optional>

#include "pvr/pipeline/compositing_strategy.hpp"
#include "pvr/pipeline/pipeline_context.hpp"

namespace pvr {

class TreeCompositing : public CompositingStrategy {
 public:
  // This rank's leaf (when it renders) and the internal nodes it hosts.
  explicit TreeCompositing(PipelineContext& ctx);

  bool accepts_leaf_image() const override { return outgoing_.empty(); }  // render ahead by one frame
  void on_leaf_image(std::uint32_t frame, SubImage part) override;
  void on_subimage(const std::vector<std::uint8_t>& bytes) override;
  void on_token(int cluster, int node, int count) override;
  bool step() override;
  nlohmann::json report() const override;

 private:
  struct Leaf {
    int cluster = 0, node = 0;
    int tokens = 0;
  };
  struct Node {
    int cluster = 0, node = 0;
    int tokens_up = 0;
    int owed[2] = {0, 0};
    std::map<std::uint32_t, std::array<std::optional<SubImage>, 2>> frames;
  };
  bool send_leaf_image();
  bool try_composite(Node& n);
  PipelineContext& ctx_;
  std::optional<Leaf> leaf_;
  std::deque<std::pair<int, std::vector<std::uint8_t>>> outgoing_;  // the leaf's (tag, message)
  std::map<std::pair<int, int>, Node> nodes_;
  nlohmann::json frames_ = nlohmann::json::array();
  std::uint64_t buffer_bytes_ = 0, buffer_bytes_peak_ = 0;
};

}  // namespace pvr
