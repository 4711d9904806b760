#include "pvr/pipeline/master.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "pvr/core/frame_path.hpp"
#include "pvr/core/progress.hpp"
#include "pvr/core/stopwatch.hpp"
#include "pvr/pipeline/actions.hpp"
#include "pvr/pipeline/roles.hpp"

namespace pvr {
namespace {

// Between a paced request and the next: long enough to yield the core, short
// against a frame (tens of milliseconds).
constexpr auto kPacingPoll = std::chrono::microseconds(200);

}  // namespace

Master::Master() { MPI_Comm_size(MPI_COMM_WORLD, &world_); }

void Master::send_action(ActionId id, const std::vector<std::uint8_t>& args) {
  const std::vector<std::uint8_t> bytes = encode_action(id, args);
  for (int r = 1; r < world_; ++r) ctx_.outbox.send(r, kTagAction, bytes);
}

void Master::configure(const FrameJob& job, std::shared_ptr<Scene> scene, const PipelineOptions& options) {
  options.validate();
  scene->validate();
  if (compositing_traits(options.compositing).needs_fragments && !scene->exchanges_fragments()) {
    throw InputError("--compositing " + to_string(options.compositing) +
                     " depth-sorts fragments: meshes only; this is a " + scene->kind() + " (use tree or binary-swap)");
  }
  if (options.image_uplink.empty() && !options.discard) validate_frame_pattern(job.out_pattern, job.rotation.frames);
  ctx_.job = job;
  ctx_.scene = std::move(scene);
  ctx_.options = options;
  ctx_.generation = ctx_.generation % (kGenerations - 1) + 1;
  ctx_.layout = make_layout(options.clusters, world_, options.compositing);
  const TransferFunction tf = load_transfer_function(job.tf);
  ctx_.tf = std::make_unique<TransferFunction>(tf);
  ctx_.trees.clear();
  ctx_.series = series_of(job);  // its frames were settled before (its rotation's frames are its steps)
  reader_.reset();
  stop_slot_.reset();
  ByteWriter args;
  args.put(ctx_.generation);
  const std::vector<std::uint8_t> rest = encode_configure(job, tf.to_text(), *ctx_.scene, options);
  args.put_bytes(rest.data(), rest.size());
  send_action(ActionId::Configure, args.bytes());
  if (!job.quiet) std::fprintf(stderr, "pvr: %d ranks: %s\n", world_, ctx_.layout.describe().c_str());
}

void Master::reframe(const FrameJob& job, std::uint32_t image_request_id) {
  // The frames' views are the master's to make (each Render carries its own): the new animation replaces the last.
  const Rotation& rotation = job.rotation;
  ctx_.job.rotation = rotation;
  ctx_.job.path = job.path;
  ctx_.job.translate = job.translate;
  ctx_.options.image_request_id = image_request_id;
  ctx_.generation = ctx_.generation % (kGenerations - 1) + 1;
  load_seconds_ = 0;
  send_action(ActionId::Reframe, encode_reframe(ctx_.generation, rotation, image_request_id));
}

void Master::load() {
  const auto start = std::chrono::steady_clock::now();
  if (ctx_.layout.cache.empty()) {
    load_and_scatter(ctx_);
    reader_ = std::make_unique<StepReader>(ctx_, 0);
    read_steps();
  } else {
    send_action(ActionId::Load);
    MPI_Status status;
    MPI_Probe(ctx_.layout.reader_of(0), ctx_.tag(kTagTrees), MPI_COMM_WORLD, &status);
    decode_trees(receive(status), ctx_);
  }
  load_seconds_ = seconds_since(start);
}

void Master::read_steps() {
  if (!reader_) return;
  while (const auto slot = reader_->next(reader_->limit())) {
    const auto start = std::chrono::steady_clock::now();
    const bool kept = scatter_step(ctx_, *slot);
    reader_->done(*slot, kept, seconds_since(start));
    if (!kept) stop_slot_ = std::min(stop_slot_.value_or(*slot), *slot);
  }
  ctx_.outbox.poll();
}

bool Master::take_message(const MPI_Status& status, std::uint64_t& raw, std::uint64_t& rle, std::uint32_t& frame) {
  std::vector<std::uint8_t> bytes = receive(status);
  if (tag_generation(status.MPI_TAG) != ctx_.generation % kGenerations) return false;  // an earlier configuration's
  ByteReader r(bytes);
  if (tag_kind(status.MPI_TAG) == kTagRepartition) {
    const auto slot = r.get<std::uint32_t>();
    stop_slot_ = std::min(stop_slot_.value_or(slot), slot);
    return false;
  }
  if (tag_kind(status.MPI_TAG) != kTagFrameDone)
    throw Error("the master got an unexpected message (tag " + std::to_string(status.MPI_TAG) + ")");
  frame = r.get<std::uint32_t>();
  raw += r.get<std::uint64_t>();
  rle += r.get<std::uint64_t>();
  return true;
}

nlohmann::json Master::render() {
  const std::vector<double> angles = ctx_.job.rotation.angles();
  const std::size_t total = angles.size();
  // Flow control (section 3.6): at most `window` frames outstanding; the window
  // starts at 1 and grows by one per frame received (slow start) up to the limit.
  // T_f estimates a frame's computation time (request to arrival); requests are
  // spaced by T_f / window, the rate at which a full window drains (Little's law).
  // Measuring request-to-arrival, not arrival intervals, keeps the pacing itself
  // out of the estimate.
  int window = 1;
  const int limit = ctx_.options.frames_in_flight;
  constexpr double kAlpha = 0.5;  // T_f = alpha T_f + (1 - alpha) M
  double estimate = 0.0;
  std::size_t next = 0, done = 0, outstanding = 0;
  std::vector<double> requested(total, 0.0), finished(total, 0.0);
  std::uint64_t raw = 0, rle = 0;
  const auto start = std::chrono::steady_clock::now();
  double last_request = -1e30;
  ProgressLine progress("pvr render", !ctx_.job.quiet && ProgressLine::stderr_is_terminal());
  // A series' step that cannot keep the partition ends the frames here at its
  // slot (stop_slot_): the caller partitions again from there.
  const auto end = [&] { return std::min<std::size_t>(total, stop_slot_.value_or(std::uint32_t(total))); };
  while (done < end()) {
    const double now = seconds_since(start);
    const double spacing = estimate / window;
    if (next < end() && outstanding < std::size_t(window) && now - last_request >= spacing) {
      ByteWriter w;
      const std::uint32_t slot = ctx_.series ? std::uint32_t(next) : 0;
      const double time = ctx_.series ? ctx_.series->step_of_frame(next).time : std::nan("");
      w.put<std::uint32_t>(std::uint32_t(next));
      put_view(w, frame_view(ctx_.job, int(next), time));
      w.put(slot);
      send_action(ActionId::Render, w.bytes());
      requested[next] = now;
      last_request = now;
      ++next;
      ++outstanding;
      // The master reading: the next steps while this frame renders.
      if (reader_) reader_->raise_limit(slot), read_steps();
      continue;
    }
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (!flag && (outstanding >= std::size_t(window) || next >= end())) {
      MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);  // nothing to send: wait
      flag = 1;
    }
    if (!flag) {
      std::this_thread::sleep_for(kPacingPoll);
      ctx_.outbox.poll();
      continue;
    }
    std::uint32_t frame = 0;
    if (!take_message(status, raw, rle, frame)) continue;
    const double t = seconds_since(start);
    finished[frame] = t;
    const double measured = t - requested[frame];
    estimate = done == 0 ? measured : kAlpha * estimate + (1 - kAlpha) * measured;
    ++done;
    --outstanding;
    window = std::min(limit, window + 1);
    progress.update(done, total, "frame " + std::to_string(done) + "/" + std::to_string(total));
  }
  progress.finish();
  nlohmann::json frames = nlohmann::json::array();
  std::vector<double> intervals;
  for (std::size_t f = 0; f < done; ++f) {
    frames.push_back({{"frame", f},
                      {"angle_degrees", angles[f]},
                      {"requested_seconds", requested[f]},
                      {"done_seconds", finished[f]},
                      {"latency_seconds", finished[f] - requested[f]}});
    if (f > 0) intervals.push_back(finished[f] - finished[f - 1]);
  }
  std::sort(intervals.begin(), intervals.end());
  const double total_s = seconds_since(start);
  nlohmann::json timing = {{"frames", frames},
                           {"load_seconds", load_seconds_},
                           {"total_seconds", total_s},
                           {"first_frame_latency_seconds", total ? finished[0] : 0.0},
                           {"steady_frame_seconds", intervals.empty() ? 0.0 : intervals[intervals.size() / 2]},
                           {"frame_time_estimate_seconds", estimate},
                           {"rle_ratio", rle ? double(raw) / double(rle) : 0.0}};
  if (stop_slot_ && *stop_slot_ < total) timing["stopped_at_frame"] = *stop_slot_;
  if (reader_ && ctx_.series) timing["master_reads"] = reader_->report();
  return timing;
}

nlohmann::json Master::finish() {
  send_action(ActionId::Finish);
  nlohmann::json ranks = nlohmann::json::array();
  for (int i = 1; i < world_; ++i) {
    MPI_Status status;
    MPI_Probe(MPI_ANY_SOURCE, ctx_.tag(kTagReport), MPI_COMM_WORLD, &status);
    const std::vector<std::uint8_t> bytes = receive(status);
    ranks.push_back(nlohmann::json::parse(std::string(bytes.begin(), bytes.end())));
  }
  std::sort(ranks.begin(), ranks.end(), [](const auto& a, const auto& b) { return a["rank"] < b["rank"]; });
  return ranks;
}

void Master::quit() {
  send_action(ActionId::Quit);
  ctx_.outbox.drain();
}

}  // namespace pvr
