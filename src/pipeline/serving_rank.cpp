#include "pvr/pipeline/serving_rank.hpp"

#include <algorithm>
#include <chrono>

#include "pvr/core/stopwatch.hpp"
#include "pvr/pipeline/actions.hpp"

namespace pvr {

ServingRank::ServingRank(int rank, SceneDecoder decode) : decode_scene_(std::move(decode)) { ctx_.rank = rank; }

void ServingRank::run() {
  while (running_) {
    // Handle everything that has arrived and do all work it allows; then block.
    bool progressed = true;
    while (progressed && running_) {
      progressed = false;
      int flag = 0;
      MPI_Status status;
      while (running_ && (MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status), flag)) {
        handle(status);
        progressed = true;
      }
      if (running_ && step()) progressed = true;
      ctx_.outbox.poll();
    }
    if (!running_) break;
    MPI_Status status;
    MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    handle(status);
  }
  ctx_.outbox.drain();
}

bool ServingRank::step() {
  bool did = false;
  // A caching rank reads its next step once the trees cut it, and within its read-ahead.
  if (reader_ && ctx_.loaded()) {
    if (const auto slot = reader_->next(reader_->limit())) {
      const auto start = std::chrono::steady_clock::now();
      const bool kept = scatter_step(ctx_, *slot);
      reader_->done(*slot, kept, seconds_since(start));
      did = true;
    }
  }
  if (renderer_ && compositing_ && renderer_->step(*compositing_)) did = true;
  if (compositing_ && compositing_->step()) did = true;
  if (collector_ && collector_->step()) did = true;
  return did;
}

ServingRank::Fate ServingRank::fate_of(int tag) const {
  const std::uint32_t generation = tag_generation(tag), current = ctx_.generation % kGenerations;
  if (generation != current) {
    // Newer: it overtook its Configure; older: a finished configuration's leftovers.
    const bool newer = ctx_.generation == 0 || (generation + kGenerations - current) % kGenerations < kGenerations / 2;
    return newer ? Fate::Wait : Fate::Drop;
  }
  // Of this configuration, but only the trees can be used before the trees.
  return ctx_.loaded() || tag_kind(tag) == kTagTrees ? Fate::Deliver : Fate::Wait;
}

void ServingRank::handle(const MPI_Status& status) {
  std::vector<std::uint8_t> bytes = receive(status);
  if (status.MPI_TAG == kTagAction) {
    dispatch_action(*this, bytes);
    return;
  }
  switch (fate_of(status.MPI_TAG)) {
    case Fate::Deliver: deliver(tag_kind(status.MPI_TAG), bytes); break;
    case Fate::Wait: early_messages_.emplace_back(status.MPI_TAG, std::move(bytes)); break;
    case Fate::Drop: break;
  }
}

void ServingRank::replay_early_messages() {
  // Deliver, in arrival order, what now belongs; keep what still waits.
  std::vector<std::pair<int, std::vector<std::uint8_t>>> waiting;
  waiting.swap(early_messages_);
  for (auto& [tag, bytes] : waiting) {
    switch (fate_of(tag)) {
      case Fate::Deliver: deliver(tag_kind(tag), bytes); break;
      case Fate::Wait: early_messages_.emplace_back(tag, std::move(bytes)); break;
      case Fate::Drop: break;
    }
  }
}

void ServingRank::deliver(int tag, const std::vector<std::uint8_t>& bytes) {
  switch (tag) {
    case kTagTrees:
      if (ctx_.loaded()) throw Error("the trees twice in one configuration");
      on_trees(bytes);
      break;
    case kTagBlock:
      if (!renderer_) throw Error("a data block for a rank that does not render");
      renderer_->on_block(bytes);
      break;
    case kTagSubImage:
      if (!compositing_) throw Error("a sub-image for a rank that does not composite");
      compositing_->on_subimage(bytes);
      break;
    case kTagToken: {
      ByteReader r(bytes);
      const int cluster = r.get<std::int32_t>(), node = r.get<std::int32_t>(), count = r.get<std::int32_t>();
      if (!compositing_) throw Error("a token for a rank with no part in compositing");
      compositing_->on_token(cluster, node, count);
      break;
    }
    case kTagFragment:
      if (!renderer_) throw Error("fragments for a rank that does not render");
      renderer_->on_fragment(bytes);
      break;
    case kTagBand:
      if (!collector_) throw Error("a band for a rank that is not the collector");
      collector_->on_band(bytes);
      break;
    default: throw Error("unexpected message tag " + std::to_string(tag));
  }
}

void ServingRank::on_trees(const std::vector<std::uint8_t>& bytes) {
  decode_trees(bytes, ctx_);
  // A caching rank has no part in compositing: it needs the trees to cut its steps.
  if (!reader_) compositing_ = make_compositing_strategy(ctx_);
  for (const auto& [frame, view, slot] : early_frames_) start_frame(frame, view, slot);
  early_frames_.clear();
  replay_early_messages();
}

void ServingRank::start_frame(std::uint32_t frame, const CameraSpec& view, std::uint32_t slot) {
  ctx_.cameras.emplace(frame, ctx_.make_camera(view));
  if (renderer_) renderer_->on_render(frame, slot);
}

void ServingRank::configure(ByteReader& args) {
  ctx_.outbox.drain();
  // The roles hold references into the context: end them before it changes.
  renderer_.reset();
  compositing_.reset();
  collector_.reset();
  ctx_.generation = args.get<std::uint32_t>();
  std::string tf_text;
  ctx_.scene = decode_configure(args, decode_scene_, ctx_.job, tf_text, ctx_.options);
  ctx_.tf = std::make_unique<TransferFunction>(TransferFunction::parse_text(tf_text, "transfer function"));
  int world = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &world);
  ctx_.layout = make_layout(ctx_.options.clusters, world, ctx_.options.compositing);
  ctx_.trees.clear();
  ctx_.cameras.clear();
  early_frames_.clear();
  for (std::size_t c = 0; c < ctx_.layout.render.size(); ++c) {
    const auto& ranks = ctx_.layout.render[c].ranks;
    for (std::size_t l = 0; l < ranks.size(); ++l) {
      if (ranks[l] == ctx_.rank) renderer_ = std::make_unique<RendererRole>(ctx_, int(c), int(l));
    }
  }
  if (ctx_.rank == ctx_.layout.collector) collector_ = std::make_unique<CollectorRole>(ctx_);
  reader_.reset();
  ctx_.series.reset();
  if (std::find(ctx_.layout.cache.begin(), ctx_.layout.cache.end(), ctx_.rank) != ctx_.layout.cache.end()) {
    ctx_.series = series_of(ctx_.job);  // as the master resolved it
    reader_ = std::make_unique<StepReader>(ctx_, ctx_.rank);
  }
  // What earlier configurations left is dropped; the trees (or more) may already be here.
  replay_early_messages();
}

void ServingRank::reframe(ByteReader& args) {
  ctx_.outbox.drain();
  decode_reframe(args, ctx_.generation, ctx_.job.rotation, ctx_.options.image_request_id);
  // The data, the trees and the leaf renderers stay; frames start again from 0,
  // and the new generation's tags keep any straggler of the last render out.
  ctx_.cameras.clear();
  early_frames_.clear();
  if (renderer_) renderer_->restart();
  if (ctx_.loaded() && !reader_) compositing_ = make_compositing_strategy(ctx_);
  if (collector_) collector_ = std::make_unique<CollectorRole>(ctx_);
  replay_early_messages();
}

void ServingRank::load(ByteReader&) {
  if (!ctx_.layout.cache.empty() && ctx_.rank == ctx_.layout.reader_of(0)) load_and_scatter(ctx_);
}

void ServingRank::render(ByteReader& args) {
  const auto frame = args.get<std::uint32_t>();
  const CameraSpec view = get_view(args);
  const auto slot = args.get<std::uint32_t>();
  if (reader_) {  // a caching rank has no other part: the frame only moves its read-ahead
    reader_->raise_limit(slot);
    return;
  }
  if (ctx_.loaded()) start_frame(frame, view, slot);
  else early_frames_.emplace_back(frame, view, slot);
}

void ServingRank::finish(ByteReader&) {
  nlohmann::json report = {{"rank", ctx_.rank}, {"bytes_sent", ctx_.outbox.bytes_sent()}};
  std::string role = "idle";
  if (renderer_) {
    report.update(renderer_->report());
    role = "render";
  }
  const nlohmann::json compositing = compositing_ ? compositing_->report() : nlohmann::json();
  if (!compositing.is_null()) {
    report["compositing"] = compositing;
    if (!renderer_) role = collector_ ? "collector+composite" : "composite";  // binary swap: renderers composite
  } else if (collector_) {
    role = "collector";
  }
  if (collector_) report["collector"] = collector_->report();
  if (reader_) {
    role = "cache";
    if (const nlohmann::json reads = ctx_.scene->data_reads(); !reads.is_null()) report["data_reads"] = reads;
    if (ctx_.series) report["series_reads"] = reader_->report();
  }
  report["role"] = role;
  ctx_.outbox.send(0, ctx_.tag(kTagReport), [&] {
    const std::string text = report.dump();
    return std::vector<std::uint8_t>(text.begin(), text.end());
  }());
}

void ServingRank::quit(ByteReader&) { running_ = false; }

}  // namespace pvr
