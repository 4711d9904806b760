#include "pvr/irregular/mesh_render_job.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "pvr/core/error.hpp"
#include "pvr/core/file_names.hpp"
#include "pvr/core/stopwatch.hpp"
#include "pvr/io/frame_sequence.hpp"
#include "pvr/io/series_plan.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "pvr/irregular/sweep/mesh_camera.hpp"
#include "pvr/irregular/sweep/naive_caster.hpp"
#include "pvr/irregular/sweep/sweep_caster.hpp"

namespace pvr {

namespace {

nlohmann::json frame_record(const MeshFrameStats& s) {
  return {{"wall_seconds", s.wall_seconds},
          {"cpu_seconds", s.cpu_seconds},
          {"events", s.events},
          {"activations", s.activations},
          {"segments", s.segments},
          {"intervals", s.intervals},
          {"pixels_covered", s.pixels_covered},
          {"peak_active_tets", s.peak_active_tets},
          {"peak_queue", s.peak_queue},
          {"slices_rebuilt", s.slices_rebuilt},
          {"depth_comparisons", s.depth_comparisons},
          {"working_bytes", s.working_bytes},
          {"working_bytes_per_thread", s.working_bytes_per_thread}};
}

// The warnings a mesh read may carry.
void warn_about(const TetMesh& mesh, const std::string& name) {
  if (mesh.repaired_orientations) {
    std::fprintf(stderr, "pvr: warning: %s: %zu inverted tetrahedra were reoriented\n", name.c_str(),
                 mesh.repaired_orientations);
  }
  if (mesh.dropped_tets) {
    std::fprintf(stderr, "pvr: warning: %s: %zu zero-volume tetrahedra of collapsed cells were left out\n",
                 name.c_str(), mesh.dropped_tets);
  }
  if (mesh.tets.empty())
    std::fprintf(stderr, "pvr: warning: %s: the mesh has no tetrahedra; the images are empty\n", name.c_str());
}

}  // namespace

int run_mesh_render_job(const MeshRenderJob& given) {
  given.settings.validate();
  MeshRenderJob job = given;
  std::optional<SeriesPlan> plan;
  if (job.mesh) settle_frames(job, 0);  // the data handed in (pvr serve) is one dataset
  else plan = plan_series(job);
  const FrameSequence sequence(job, job.on_frame, plan ? &*plan : nullptr);
  const TransferFunction tf = load_transfer_function(job.tf);
  const auto load_start = std::chrono::steady_clock::now();
  std::shared_ptr<const TetMesh> loaded = job.mesh;
  if (!loaded) {
    loaded = std::make_shared<const TetMesh>(plan ? load_mesh_step(plan->step_of_frame(0), job.array, job.source)
                                                  : load_mesh(job.dataset, job.array, job.source));
  }
  // Reading and the topology (finish_tet_mesh); 0 for a mesh handed in.
  double load_seconds = job.mesh ? 0.0 : seconds_since(load_start);
  if (!job.quiet) warn_about(*loaded, plan ? plan->step_of_frame(0).describe() : job.dataset);

  std::ofstream scanlines;
  if (!job.settings.scanline_path.empty()) {
    scanlines.open(job.settings.scanline_path);
    if (!scanlines) throw Error(job.settings.scanline_path + ": cannot write the scanline statistics");
    scanlines << "frame,row,active_tets,active_edges,segments,events,seconds\n";
  }
  MeshRenderSettings settings = job.settings;
  settings.scanline_stats = settings.scanline_stats || !job.settings.scanline_path.empty();

  // Lock-step: the box tree is built once for all frames.
  const auto make_tree = [&](const TetMesh& m) {
    return settings.slices == SliceUpdate::LockStep && !settings.reference ? std::make_unique<const TetBoxTree>(m)
                                                                           : nullptr;
  };
  std::unique_ptr<const TetBoxTree> tree = make_tree(*loaded);
  // A series: each step read as its frame comes. A step with the previous one's
  // topology (topology_key) keeps the box tree; only its scalars are new.
  const TimeStep* shown = plan ? &plan->step_of_frame(0) : nullptr;
  MeshTopologyKey key = plan ? topology_key(*loaded) : MeshTopologyKey{};
  std::size_t topology_changes = 0, steps_read = plan ? 1 : 0;
  const auto show = [&](std::size_t f) {
    if (!plan || &plan->step_of_frame(f) == shown) return 0.0;
    const auto start = std::chrono::steady_clock::now();
    shown = &plan->step_of_frame(f);
    auto next = std::make_shared<const TetMesh>(load_mesh_step(*shown, job.array, job.source));
    if (!job.quiet) warn_about(*next, shown->describe());
    const MeshTopologyKey next_key = topology_key(*next);
    ++steps_read;
    if (next_key != key) {
      ++topology_changes, key = next_key;
      tree.reset();
      tree = make_tree(*next);
    }
    loaded = std::move(next);
    const double seconds = seconds_since(start);
    load_seconds += seconds;
    return seconds;
  };
  double seconds = 0;
  const nlohmann::json frames =
      sequence.run([&](int f, const CameraSpec& view, const FrameSequence::Progress& on_rows, nlohmann::json& record) {
        const double read = show(std::size_t(f));
        const TetMesh& mesh = *loaded;
        const MeshCamera camera(mesh, view, job.width, job.height);
        MeshFrameStats stats;
        const Image image = settings.reference
                                ? render_mesh_reference(mesh, tf, camera, settings, &stats, on_rows)
                                : render_mesh_sweep(mesh, tf, camera, settings, &stats, on_rows, tree.get());
        seconds += stats.wall_seconds;
        record = frame_record(stats);
        if (plan) record["read_seconds"] = read;
        for (const ScanlineStats& l : stats.scanlines) {
          scanlines << f << ',' << l.row << ',' << l.active_tets << ',' << l.active_edges << ',' << l.segments << ','
                    << l.events << ',' << l.seconds << '\n';
        }
        return image;
      });
  if (scanlines.is_open() && !scanlines.flush()) throw Error(job.settings.scanline_path + ": write failed");

  const TetMesh& mesh = *loaded;
  MeshRenderSettings reported = settings;  // the unit length the frames used
  reported.unit_length = settings.unit_length > 0 ? settings.unit_length : default_unit_length(mesh);
  nlohmann::json extra = {{"mesh",
                           {{"vertices", mesh.positions.size()},
                            {"tetrahedra", mesh.tets.size()},
                            {"external_faces", mesh.external_faces},
                            {"external_vertices", mesh.external_vertices.size()},
                            {"components", mesh.components},
                            {"repaired_orientations", mesh.repaired_orientations},
                            {"dropped_tets", mesh.dropped_tets},
                            {"scalar_range", {mesh.scalar_min, mesh.scalar_max}},
                            {"load_seconds", load_seconds}}}};
  if (plan) {
    extra["series"] = sequence.series_stats(load_seconds);
    extra["series"]["steps_read"] = steps_read;
    extra["series"]["topology_changes"] = topology_changes;  // steps whose mesh differs from the one before
  }
  sequence.write_stats(
      plan ? plan->series.spec : mesh.description, mesh_knobs().stats(reported),
      {{"mesh", mesh.bytes()}, {"bytes_per_tet", mesh.bytes_per_tet()}, {"box_tree", tree ? tree->bytes() : 0}}, frames,
      extra);
  if (!job.quiet) {
    std::fprintf(stderr, "pvr: %zu tetrahedra (%.0f bytes each), %zu frame%s in %.0f ms, %s\n", mesh.tets.size(),
                 mesh.bytes_per_tet(), sequence.size(), sequence.size() == 1 ? "" : "s", seconds * 1e3,
                 sequence.files().c_str());
  }
  return int(sequence.size());
}

}  // namespace pvr
