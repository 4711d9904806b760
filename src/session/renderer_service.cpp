#include "pvr/session/renderer_service.hpp"

#include <mpi.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>

#include "pvr/core/error.hpp"
#include "pvr/core/frame_path.hpp"
#include "pvr/core/stopwatch.hpp"
#include "pvr/io/image_io.hpp"
#include "pvr/io/series_plan.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/io/vtk_xml_image.hpp"
#include "pvr/irregular/mesh_render_job.hpp"
#include "pvr/net/messages.hpp"
#include "pvr/pipeline/actions.hpp"
#include "pvr/pipeline/cluster_layout.hpp"
#include "pvr/pipeline/image_uplink.hpp"
#include "pvr/pipeline/master.hpp"
#include "pvr/pipeline/performance_model.hpp"
#include "pvr/pipeline/pipeline_job.hpp"
#include "pvr/pipeline/serving_rank.hpp"
#include "pvr/scenes/mesh_scene.hpp"
#include "pvr/scenes/scene_decoder.hpp"
#include "pvr/scenes/volume_scene.hpp"
#include "pvr/session/session_log.hpp"
#include "pvr/session/session_settings.hpp"

namespace pvr {
namespace {

// Per rank: its role and the seconds it spent rendering or compositing (the
// GUI's per-rank plot); the full records stay in pvr render --stats.
nlohmann::json busy_time_per_rank(const nlohmann::json& ranks) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : ranks) {
    double busy = 0;
    if (r.contains("frames") && r.value("role", "") == "render") {
      for (const auto& f : r["frames"]) busy += f.value("render_wall_seconds", 0.0);
    }
    if (r.contains("compositing")) {
      for (const auto& f : r["compositing"]["frames"]) busy += f.value("composite_seconds", 0.0);
    }
    out.push_back({{"rank", r.value("rank", 0)}, {"role", r.value("role", "")}, {"busy_seconds", busy}});
  }
  return out;
}

// Rank 0's side of the session.
class RendererService {
 public:
  RendererService(const Endpoint& session, int world)
      : control_(connect_tcp(session)), session_(session), world_(world) {
    greet_session(control_, "pvr serve control, " + std::to_string(world) + " ranks");
    if (world_ > 1) master_ = std::make_unique<Master>();
  }

  void run() {
    while (true) {
      std::optional<Frame> f;
      try {
        f = control_.receive(-1);
      } catch (const ConnectionClosed&) {
        break;  // the session is gone: nothing left to serve
      }
      if (f->type == MessageType::Close || f->type == MessageType::Bye) break;
      try {
        handle(*f);
      } catch (const InputError& e) {
        reply_error(f->request_id, e.what());
      } catch (const ProtocolFailure& e) {
        reply_error(f->request_id, e.what(), e.code());
      }
    }
    if (master_) master_->quit();
  }

 private:
  void handle(const Frame& f) {
    switch (f.type) {
      case MessageType::Set: apply_session_options(settings_, decode_set(f)); return;
      case MessageType::Render: render(f.request_id, decode_render(f)); return;
      case MessageType::Status: reply(MessageType::Status, f.request_id, status().dump()); return;
      case MessageType::Perf: reply(MessageType::Perf, f.request_id, performance(decode_text(f)).dump()); return;
      default:
        throw ProtocolFailure(ProtocolError::UnknownType, "pvr serve does not take " + to_string(f.type) + " messages");
    }
  }

  // A caching rank reads the data: here only whether it is there is checked.
  static void check_file(const std::string& path) {
    if (!path.empty() && !std::filesystem::is_regular_file(path))
      throw InputError(path + ": no such file on the renderer's machine");
  }

  void reply(MessageType type, std::uint32_t id, const std::string& text) {
    control_.send(make_frame(type, id, encode_text(text), true));
  }
  void reply_error(std::uint32_t id, const std::string& text, ProtocolError code = ProtocolError::RequestFailed) {
    control_.send(make_frame(MessageType::Error, id, encode_error({code, text}), true));
  }

  std::shared_ptr<const Volume> volume_for(const std::string& dataset, const std::string& array) {
    const std::string name = dataset + "\n" + array;
    if (volume_name_ != name || !volume_) {
      volume_.reset();
      volume_ = std::make_shared<const Volume>(read_volume(dataset, array));
      volume_name_ = name;
    }
    return volume_;
  }

  // The mesh of the current settings, kept between renders while they name the same one.
  std::shared_ptr<const TetMesh> mesh_for(const MeshRenderJob& job) {
    const std::string name = job.dataset + "\n" + job.array + "\n" + job.source.q_file + "\n" + job.source.field +
                             "\n" + std::to_string(job.source.stride);
    if (mesh_name_ != name || !mesh_) {
      mesh_.reset();
      mesh_ = std::make_shared<const TetMesh>(load_mesh(job.dataset, job.array, job.source));
      mesh_name_ = name;
    }
    return mesh_;
  }

  void send_image(std::uint32_t id, int frame, const Image& image) {
    control_.send(
        make_frame(MessageType::Image, id,
                   encode_image(std::uint32_t(frame), std::uint32_t(image.width()), std::uint32_t(image.height()),
                                image.to_rgb8(), settings_.rle ? ImageEncoding::RleRgb8 : ImageEncoding::Rgb8),
                   true));
  }

  // Where a render's frames go: sent to pvrsh, written where pvrd runs (-keep), or dropped (-discard).
  std::function<void(int, const Image&)> frame_sink(std::uint32_t id) {
    if (settings_.pipeline.discard) return [](int, const Image&) {};
    if (!settings_.keep_dir.empty()) {
      std::filesystem::create_directories(settings_.keep_dir);
      return [dir = settings_.keep_dir](int frame, const Image& image) {
        write_image(format_frame_path(dir + "/frame_%05d.png", frame), image);
      };
    }
    return [this, id](int frame, const Image& image) { send_image(id, frame, image); };
  }

  void render(std::uint32_t id, const RenderMessage& m) {
    check_ready_to_render(settings_);
    const bool mesh = renders_mesh(settings_);
    VolumeRenderJob job = settings_.job;
    job.quiet = true;
    job.rotation.axis = {m.axis[0], m.axis[1], m.axis[2]};
    job.rotation.start_degrees = m.start_degrees;
    job.rotation.end_degrees = m.end_degrees;
    job.rotation.frames = std::max(1, int(m.frames));
    // `render path FILE` (the file here, where the renderer runs) and `render translate DX,DY,DZ N`.
    if (!m.path.empty()) job.path = read_camera_path(m.path);
    if (!m.translate.empty()) {
      const auto space = m.translate.find(' ');
      job.translate = parse_translation(m.translate.substr(0, space),
                                        space == std::string::npos ? "" : m.translate.substr(space + 1));
    }
    // `render time`: a series' steps, one frame a step, read as they come (never held between renders).
    job.time = m.time.empty() ? TimeSelection{} : parse_time_indices(m.time, "render time");
    FrameJob planned = job;
    const std::optional<SeriesPlan> plan = plan_series(planned);
    if (m.frames != 0 && planned.rotation.frames != int(m.frames)) {
      throw InputError("render: " + std::to_string(planned.rotation.frames) +
                       " frames (steps, path or translation), but " + std::to_string(m.frames) + " asked for");
    }
    job.rotation.frames = planned.rotation.frames;
    MeshRenderJob meshes = mesh_job(settings_);
    static_cast<FrameJob&>(meshes) = job;
    nlohmann::json result = {{"frames", job.rotation.frames}, {"ranks", world_}};
    if (plan) {
      nlohmann::json steps = nlohmann::json::array();
      for (std::size_t f = 0; f < plan->steps.size(); ++f)
        steps.push_back({{"frame", f}, {"step", plan->steps[f]}, {"time", plan->step_of_frame(f).time}});
      result["steps"] = steps;
    }
    if (!settings_.keep_dir.empty() && !settings_.pipeline.discard) result["kept"] = settings_.keep_dir;
    if (!master_) {
      // One rank: render here; each frame goes where the session's settings say.
      const auto start = std::chrono::steady_clock::now();
      if (mesh) {
        if (!plan) meshes.mesh = mesh_for(meshes);
        meshes.on_frame = frame_sink(id);
        run_mesh_render_job(meshes);
      } else {
        if (!plan) job.volume = volume_for(job.dataset, job.array);
        job.on_frame = frame_sink(id);
        run_volume_render_job(job);
      }
      result["timing"] = {{"total_seconds", seconds_since(start)}};
      last_model_ = nullptr;
    } else {
      PipelineOptions options = settings_.pipeline;
      // The collector sends the frames to pvrsh, writes them where pvrd runs (-keep), or drops them.
      const bool keep = !settings_.keep_dir.empty() && !options.discard;
      if (!keep && !options.discard) options.image_uplink = session_.text();
      options.image_request_id = id;
      options.image_rle = settings_.rle;
      if (keep) {
        std::filesystem::create_directories(settings_.keep_dir);
        job.out_pattern = settings_.keep_dir + "/frame_%05d.png";
      }
      // Everything that can fail on bad input fails here, before any rank is told to work.
      (void)make_layout(options.clusters, world_, options.compositing);
      // A .pvti or .pvtu is read in place by the ranks, never whole here; a series' steps by the data-reading ranks.
      const bool master_reads = !plan && !is_vtk_piece_index(job.dataset) &&
                                std::none_of(options.clusters.begin(), options.clusters.end(),
                                             [](const ClusterSpec& c) { return c.kind == ClusterKind::Cache; });
      std::shared_ptr<Scene> scene;
      if (mesh) {
        std::shared_ptr<const TetMesh> data;
        if (master_reads) data = mesh_for(meshes);
        else if (plan) (void)0;
        else if (!is_vtk_piece_index(job.dataset)) check_file(meshes.dataset), check_file(meshes.source.q_file);
        else check_file(meshes.dataset);
        scene = std::make_shared<MeshScene>(settings_.mesh, std::move(data));
      } else {
        job.settings.validate();
        std::shared_ptr<const Volume> volume;
        if (master_reads) volume = volume_for(job.dataset, job.array);
        else if (!plan && !job.dataset.starts_with("gen:")) check_file(job.dataset);
        scene = std::make_shared<VolumeScene>(volume_scene_settings(settings_), std::move(volume));
      }
      // Only the view changed since the last render: the ranks keep their data,
      // partition and roles (Reframe), and the render costs the frames alone.
      // A series' steps come anew each render: it configures.
      FrameJob unrotated = job;
      unrotated.rotation = {};
      PipelineOptions unrequested = options;
      unrequested.image_request_id = 0;
      const std::vector<std::uint8_t> key = encode_configure(unrotated, job.tf, *scene, unrequested);
      const bool reframe = key == configured_ && !plan;
      configured_ = plan ? std::vector<std::uint8_t>{} : key;
      try {
        if (plan) {
          const nlohmann::json doc = render_series(*master_, {job, std::move(scene), options}, *plan);
          result["timing"] = doc["timing"];
          result["ranks"] = busy_time_per_rank(doc["ranks"]);
          result["series"] = doc["series"];
          result["layout"] = master_->context().layout.describe();
          result["state_kept"] = false;
          last_model_ = nullptr;
        } else {
          if (!reframe) master_->configure(job, std::move(scene), options);
          if (reframe) master_->reframe(job, id);
          else master_->load();
          result["timing"] = master_->render();
          const nlohmann::json ranks = master_->finish();
          last_model_ = performance_model(master_->context(), ranks, result["timing"]);
          result["ranks"] = busy_time_per_rank(ranks);
          result["model"] = last_model_;
          result["layout"] = master_->context().layout.describe();
          result["state_kept"] = reframe;
        }
      } catch (const InputError& e) {
        // A bad step: the other ranks may wait on it: the job cannot go on. pvrd reports it.
        SessionLog("pvr serve").line(e.what());
        MPI_Abort(MPI_COMM_WORLD, 2);
      } catch (const std::exception& e) {
        // The other ranks are mid-action: the job cannot go on. pvrd reports it.
        SessionLog("pvr serve").line(e.what());
        MPI_Abort(MPI_COMM_WORLD, 1);
      }
    }
    ++renders_;
    reply(MessageType::Status, id, result.dump());
  }

  nlohmann::json status() const {
    nlohmann::json s = {{"ranks", world_},
                        {"renders", renders_},
                        {"dataset", settings_.job.dataset},
                        {"image", {settings_.job.width, settings_.job.height}},
                        {"encoding", settings_.rle ? "rle" : "raw"}};
    if (world_ > 1) {
      try {
        s["layout"] = make_layout(settings_.pipeline.clusters, world_, settings_.pipeline.compositing).describe();
      } catch (const InputError& e) {
        s["layout"] = std::string("invalid: ") + e.what();
      }
    }
    return s;
  }

  nlohmann::json performance(const std::string& request) const {
    if (request != "memory cluster" && request != "comp cluster latency") {
      throw InputError("bad performance request \"" + request +
                       "\": must be \"memory cluster\" or \"comp cluster latency\"");
    }
    if (last_model_.is_null()) {
      throw InputError(world_ > 1 ? "no frames rendered in this configuration yet: render first"
                                  : "one rank renders alone: there are no clusters to report on");
    }
    if (request == "memory cluster") return last_model_["memory_per_cluster"];
    const double t_c = last_model_["t_c_seconds"].get<double>();
    const int m = last_model_["m_levels"].get<int>();
    return {{"t_c_seconds", t_c}, {"m_levels", m}, {"latency_seconds", m * t_c}};
  }

  Connection control_;
  Endpoint session_;
  int world_;
  std::unique_ptr<Master> master_;
  // The last configuration the ranks hold (its Configure payload, rotation and
  // request id left out): a render that matches it only reframes.
  std::vector<std::uint8_t> configured_;
  SessionSettings settings_;
  std::shared_ptr<const Volume> volume_;
  std::string volume_name_;
  std::shared_ptr<const TetMesh> mesh_;
  std::string mesh_name_;
  nlohmann::json last_model_;
  int renders_ = 0;
};

}  // namespace

int run_renderer_service(const Endpoint& session) {
  int world = 1, rank = 0;
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised) {
    MPI_Comm_size(MPI_COMM_WORLD, &world);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  }
  try {
    if (rank != 0) {
      ServingRank(rank, decode_scene).run();
      return 0;
    }
    RendererService(session, world).run();
    return 0;
  } catch (const std::exception& e) {
    SessionLog("pvr serve: rank " + std::to_string(rank)).line(e.what());
    if (world > 1) MPI_Abort(MPI_COMM_WORLD, 1);
    return 1;
  }
}

}  // namespace pvr
