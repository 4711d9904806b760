#pragma once
// The rank roles of the pipeline below the master.
#include <array>
#include <deque>
#include <map>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "pvr/core/sub_image.hpp"
#include "pvr/pipeline/leaf_renderer.hpp"
#include "pvr/pipeline/pipeline_context.hpp"

namespace pvr {

// Tokens are returned once this many are owed (lazily), at least one.
inline int lazy_token_batch(int tokens) { return std::max(1, (tokens + 1) / 2); }

// Has the scene read and partitioned for every rendering cluster, and sends the
// trees to every rank and each leaf's bytes to its renderer (the master's or
// the caching rank's job).
void load_and_scatter(PipelineContext& ctx);

// A rendering rank: one BSP leaf of one rendering cluster, whatever the scene's leaves are.
class RendererRole {
 public:
  RendererRole(PipelineContext& ctx, int cluster, int leaf);
  void on_block(const std::vector<std::uint8_t>& bytes);
  void on_render(std::uint32_t frame);
  void on_token(int count) { tokens_ += count; }
  bool step();  // renders or sends one thing; false when it must wait
  nlohmann::json report() const;

 private:
  void render(std::uint32_t frame);
  PipelineContext& ctx_;
  int cluster_, leaf_;
  int tokens_;
  std::unique_ptr<LeafRenderer> leaf_renderer_;
  std::deque<std::uint32_t> pending_;
  std::deque<std::pair<int, std::vector<std::uint8_t>>> outgoing_;  // (tag, message)
  nlohmann::json frames_ = nlohmann::json::array();
  std::uint64_t image_bytes_peak_ = 0;
};

// Internal nodes of compositing trees hosted on one rank (a compositing rank,
// or the collector for groups without a compositing cluster).
class CompositorHost {
 public:
  explicit CompositorHost(PipelineContext& ctx) : ctx_(ctx) {}
  void host(int cluster, int node);
  void on_subimage(const std::vector<std::uint8_t>& bytes);
  void on_token(int cluster, int node, int count);
  bool step();
  nlohmann::json report() const;

 private:
  struct Node {
    int cluster = 0, node = 0;
    int tokens_up = 0;
    int owed[2] = {0, 0};
    std::map<std::uint32_t, std::array<std::optional<SubImage>, 2>> frames;
  };
  bool try_composite(Node& n);
  PipelineContext& ctx_;
  std::map<std::pair<int, int>, Node> nodes_;
  nlohmann::json frames_ = nlohmann::json::array();
  std::uint64_t buffer_bytes_ = 0, buffer_bytes_peak_ = 0;
};

// The collector: assembles bands into frames, in order; RLE-encodes them;
// writes PNGs or discards them; tells the master each frame is done.
class CollectorRole {
 public:
  explicit CollectorRole(PipelineContext& ctx) : ctx_(ctx) {}
  void on_band(const std::vector<std::uint8_t>& bytes);
  bool step();
  nlohmann::json report() const;

 private:
  struct Frame {
    std::vector<std::uint8_t> rgb;
    int bands = 0;
  };
  PipelineContext& ctx_;
  std::map<std::uint32_t, Frame> frames_;
  std::uint32_t next_ = 0;
  std::map<int, int> owed_;  // tokens owed to each cluster's root
  std::uint64_t raw_bytes_ = 0, rle_bytes_ = 0;
  nlohmann::json written_ = nlohmann::json::array();
};

// SubImage <-> message bytes.
std::vector<std::uint8_t> encode_subimage(std::uint32_t frame, int cluster, int node, const SubImage& image);
std::vector<std::uint8_t> encode_band(std::uint32_t frame, int cluster, const SubImage& image);

}  // namespace pvr
