// pvr: the renderer's command line. Parsing only; the work is in libpvr.
#include <cstdio>
#include <iostream>

#include <mpi.h>
#include <omp.h>

#include <CLI/CLI.hpp>

#include "pvr/core/error.hpp"
#include "pvr/io/image_io.hpp"
#include "pvr/irregular/mesh_render_job.hpp"
#include "pvr/scenes/volume_pipeline_job.hpp"
#include "pvr/regular/render_job.hpp"
#include "pvr/core/image_size.hpp"
#include "pvr/session/renderer_service.hpp"
#include "pvr/tin/tin_job.hpp"

namespace {

glm::dvec3 parse_vector(const std::string& text, const std::string& option) {
  double v[3];
  char extra = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &extra) != 3) {
    throw pvr::InputError(option + ": expected X,Y,Z, found '" + text + "'");
  }
  return {v[0], v[1], v[2]};
}

}  // namespace

int main(int argc, char** argv) {
  const bool mpi = pvr::launched_by_mpi();
  int world = 1, rank = 0;
  if (mpi) {
    MPI_Init(&argc, &argv);
    MPI_Comm_size(MPI_COMM_WORLD, &world);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    // Ranks sharing a node share its cores, unless OMP_NUM_THREADS says otherwise.
    const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
    if (!std::getenv("OMP_NUM_THREADS") && local) omp_set_num_threads(std::max(1, omp_get_num_procs() / std::max(1, std::atoi(local))));
  }
  const auto finish = [&](int code) {
    if (mpi) MPI_Finalize();
    return code;
  };
  std::vector<std::string> args(argv + 1, argv + argc);
  pvr::PipelineOptions pipeline;
  try {
    pipeline.clusters = pvr::take_cluster_arguments(args);
  } catch (const pvr::InputError& e) {
    if (rank == 0) std::fprintf(stderr, "pvr: %s\n", e.what());
    return finish(2);
  }
  std::reverse(args.begin(), args.end());  // CLI11 takes a reversed vector

  CLI::App app{"PVR: parallel volume renderer", "pvr"};  // named: args come as a vector, not argv
  app.require_subcommand(1);

  pvr::RenderJob job;
  std::string size = "512x512", presence = "on", exp = "exact", shading = "none";
  std::vector<std::string> rotate;
  std::string eye, center = "0,0,0", up = "0,1,0";
  double fov = 0;
  CLI::App* render = app.add_subcommand("render", "Render a regular volume or a tetrahedral mesh to image files");
  render->add_option("dataset", job.dataset,
                     "Volume file (.slc .nrrd .nhdr .mhd .mha .vtk) or gen:blobs:SIZE; or a tetrahedral mesh "
                     "(.tet .node/.ele, .vtk UNSTRUCTURED_GRID) or a PLOT3D XYZ file with --q")->required();
  render->add_option("--tf", job.tf, "Transfer function file, or an inline list \"{s r g b o} ...\"")->required();
  render->add_option("--size", size, "Image size WxH")->capture_default_str();
  render->add_option("--out", job.out_pattern, "Output path, printf-style frame number (out/f%03d.png); .png or .exr")->required();
  render->add_option("--rotate", rotate, "Rotation axis and frames: X,Y,Z S,E:N")->expected(2);
  std::vector<CLI::Option*> regular_only, mesh_only;
  regular_only.push_back(render->add_option("--step", job.settings.step, "Sample step in voxels")->capture_default_str());
  regular_only.push_back(render->add_option("--presence", presence, "PARC presence acceleration")->check(CLI::IsMember({"on", "off"}))->capture_default_str());
  regular_only.push_back(render->add_option("--supervoxel", job.settings.supervoxel, "Supervoxel edge in voxels")->capture_default_str());
  regular_only.push_back(render->add_option("--exp", exp, "Exponential model")->check(CLI::IsMember(pvr::kExponentialModelNames.names()))->capture_default_str());
  render->add_option("--ert", job.settings.ert, "Early ray termination opacity (1 disables)")->capture_default_str();
  regular_only.push_back(render->add_option("--shading", shading, "Shading model")->check(CLI::IsMember(pvr::kShadingNames.names()))->capture_default_str());
  render->add_option("--perspective", fov, "Perspective projection with this vertical field of view (degrees)");
  render->add_option("--zoom", job.camera.zoom, "Magnification (1 frames the volume's bounding sphere)")->capture_default_str();
  render->add_option("--eye", eye, "Look-at view: eye position X,Y,Z (replaces the rotation's view)");
  render->add_option("--center", center, "Look-at view: point looked at")->capture_default_str();
  render->add_option("--up", up, "Look-at view: up direction")->capture_default_str();
  render->add_flag("--reference", job.settings.reference, "High-accuracy reference mode");
  render->add_option("--stats", job.stats_path, "Write per-frame statistics as JSON");
  render->add_flag("--quiet", job.quiet, "No progress line or summary");
  pvr::MeshRenderJob mesh_job;
  std::string integration = "exact", order = "incremental", slices = "sweep";
  auto* mesh_options = "Tetrahedral meshes (sweep-plane ray caster)";
  mesh_only.push_back(render->add_option("--q", mesh_job.q_file, "PLOT3D Q file: the dataset is a PLOT3D XYZ grid")->group(mesh_options));
  mesh_only.push_back(render->add_option("--field", mesh_job.field, "PLOT3D quantity")
      ->check(CLI::IsMember({"density", "pressure", "velocity", "x-momentum", "y-momentum", "z-momentum", "energy"}))
      ->capture_default_str()->group(mesh_options));
  mesh_only.push_back(render->add_option("--stride", mesh_job.stride, "PLOT3D: keep every Nth grid line (a coarser mesh)")
      ->capture_default_str()->group(mesh_options));
  mesh_only.push_back(render->add_option("--integration", integration, "Per-segment integration: exact, midpoint or preintegrated")
      ->check(CLI::IsMember(pvr::kSegmentIntegrationNames.names()))->capture_default_str()->group(mesh_options));
  mesh_only.push_back(render->add_option("--order", order, "Depth order along a scanline: incremental (reused pixel to pixel), coherent (and scanline to scanline) or tree (balanced tree)")
      ->check(CLI::IsMember(pvr::kDepthOrderNames.names()))->capture_default_str()->group(mesh_options));
  mesh_only.push_back(render->add_option("--slices", slices,
                                         "Scanline to scanline: sweep (events), or lockstep (events vs. rebuilding the slice, whichever is first)")
      ->check(CLI::IsMember(pvr::kSliceUpdateNames.names()))->capture_default_str()->group(mesh_options));
  mesh_only.push_back(render->add_option("--threads", mesh_job.settings.threads, "Threads (bands of scanlines); 0: all cores")
      ->capture_default_str()->group(mesh_options));
  mesh_only.push_back(render->add_option("--unit-length", mesh_job.settings.unit_length,
                                         "World length of one opacity unit (0: bounding-box diagonal / 100)")
      ->capture_default_str()->group(mesh_options));
  mesh_only.push_back(render->add_option("--scanline-stats", mesh_job.scanline_path,
                                         "CSV per scanline: active tetrahedra and edges, segments, events, seconds")->group(mesh_options));
  std::string balance = "content", compositing = "tree";
  double memory_cap_mib = 0;
  auto* mpi_options = "MPI pipeline (under mpirun)";
  regular_only.push_back(render->add_option("--balance", balance, "Partition: content (full supervoxels) or naive (equal volume)")
      ->check(CLI::IsMember(pvr::kBalanceNames.names()))->capture_default_str()->group(mpi_options));
  regular_only.push_back(render->add_option("--balance-supervoxel", pipeline.balance_supervoxel, "Supervoxel edge the partition balances")
      ->capture_default_str()->group(mpi_options));
  regular_only.push_back(render->add_option("--compositing", compositing,
                                            "tree (compositing ranks, the BSP tree's shape) or binary-swap (the renderers swap halves)")
      ->check(CLI::IsMember(pvr::kCompositingNames.names()))->capture_default_str()->group(mpi_options));
  regular_only.push_back(render->add_option("--tokens", pipeline.tokens, "Sub-images a child may send ahead of its parent")
      ->capture_default_str()->group(mpi_options));
  regular_only.push_back(render->add_option("--frames-in-flight", pipeline.frames_in_flight, "Most frames requested and not yet done")
      ->capture_default_str()->group(mpi_options));
  regular_only.push_back(render->add_option("--memory-cap", memory_cap_mib, "Voxel memory per rendering rank, MiB (0: no cap)")->group(mpi_options));
  regular_only.push_back(render->add_flag("--discard", pipeline.discard, "The collector drops frames (performance runs)")->group(mpi_options));
  // --cluster and --group are read before CLI11 (take_cluster_arguments); listed here for --help.
  std::string cluster_help, group_help;
  render->add_option("--cluster", cluster_help, "r,N | c[,N] | cache,1: a rendering, compositing or caching cluster")->group(mpi_options);
  render->add_option("--group", group_help, "After --cluster: its clusters' group numbers, e.g. 0,0,1,1")->group(mpi_options);

  pvr::TinJob tin;
  std::string feasibility = "weak";
  CLI::App* tin_cmd = app.add_subcommand("tin", "Simplify a DEM into a TIN within a vertical error (Greedy-Cuts)");
  tin_cmd->add_option("dem", tin.dem, "DEM file: .asc (ESRI), .dem (USGS), .hgt (SRTM), .tif, or raw with --raw")->required();
  CLI::Option* epsilon_option = tin_cmd->add_option("--epsilon", tin.options.epsilon, "Largest vertical error (or --hierarchy)");
  tin_cmd->add_option("--feasibility", feasibility, "weak: at grid points; strong: on the whole surface")
      ->check(CLI::IsMember({"weak", "strong"}))->capture_default_str();
  tin_cmd->add_option("--raw", tin.raw_layout, "Layout of a raw DEM: WxH:TYPE[:little|big][:nodata=V]");
  tin_cmd->add_option("--out", tin.out, "TIN file: .obj, .ply or .off");
  tin_cmd->add_flag("--georef", tin.georef, "Write map coordinates instead of column/row");
  tin_cmd->add_option("--stats", tin.stats_path, "Counts, time, memory and the checker's errors as JSON");
  std::string method = "greedy-cuts", hierarchy;
  tin_cmd->add_option("--method", method, "greedy-cuts, or insertion (the top-down baseline)")
      ->check(CLI::IsMember({"greedy-cuts", "insertion"}))->capture_default_str();
  tin_cmd->add_option("--features", tin.features_path, "Point and edge features to keep (docs/formats.md)");
  tin_cmd->add_option("--hierarchy", hierarchy, "Decreasing epsilons E1,E2,...: one TIN each, OUT_e<E>.ext");
  tin_cmd->add_option("--png", tin.png_path, "Preview: the shaded DEM with the TIN's edges");
  tin_cmd->add_option("--bite-reach", tin.options.bite_reach,
                      "Greedy biting starts this many edge lengths inwards (the dissertation: 1)")->capture_default_str();
  bool one_pass = false, allow_fallbacks = false;
  tin_cmd->add_flag("--allow-fallbacks", allow_fallbacks,
                    "Strong: one pass, taking least-deviation ears at dead ends (the dissertation's relaxation)");
  tin_cmd->add_flag("--one-pass", one_pass, "Weak: only the weak pass (faster; by default the strong pass runs too and the smaller TIN is kept)");
  tin_cmd->add_option("--window", tin.window, "C0,R0,W,H: only this window of the DEM (e.g. Table 1's 120x120)");
  bool no_check = false;
  tin_cmd->add_flag("--no-check", no_check, "With --stats: skip the checker (and keeping the triangles), for memory runs");
  tin_cmd->add_flag("--quiet", tin.quiet, "No summary line");

  std::string connect;
  CLI::App* serve = app.add_subcommand("serve", "Serve a pvrd session (pvrd starts this under mpirun)");
  serve->add_option("--connect", connect, "HOST:PORT of the pvrd session to connect back to")->required();

  std::string image_a, image_b;
  double max_abs = -1;
  CLI::App* compare = app.add_subcommand("compare", "Compare two images as 8-bit RGB (OpenImageIO)");
  compare->add_option("a", image_a, "First image")->required();
  compare->add_option("b", image_b, "Second image")->required();
  compare->add_option("--max-abs", max_abs, "Fail (exit 1) if any channel differs by more than this (0..1)");

  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return finish(rank == 0 ? app.exit(e) : 0);
    if (rank == 0) std::fprintf(stderr, "pvr: %s\n", e.what());
    return finish(2);
  }

  try {
    if (*render) {
      // The image and the view, alike for volumes and meshes.
      const auto [w, h] = pvr::parse_image_size(size, "--size");
      job.width = w;
      job.height = h;
      if (!rotate.empty()) job.rotation = pvr::parse_rotation(rotate[0], rotate[1]);
      if (render->count("--perspective")) {
        job.camera.projection = pvr::Projection::Perspective;
        job.camera.fov_degrees = fov;
      }
      if (!eye.empty()) {
        job.camera.look_at = pvr::LookAt{parse_vector(eye, "--eye"), parse_vector(center, "--center"),
                                         parse_vector(up, "--up")};
      }
    }
    if (*render && (!mesh_job.q_file.empty() || pvr::is_mesh_dataset(job.dataset))) {
      for (CLI::Option* o : regular_only)
        if (o->count()) throw pvr::InputError(o->get_name() + " applies to regular volumes only, not to the mesh " + job.dataset);
      if (!pipeline.clusters.empty()) throw pvr::InputError("--cluster applies to regular volumes only, not to the mesh " + job.dataset);
      if (world > 1) {
        throw pvr::InputError("meshes are rendered by one process (its threads, --threads) for now; run pvr render " + job.dataset +
                              " without mpirun");
      }
      static_cast<pvr::FrameJob&>(mesh_job) = job;  // the shared part, as parsed
      mesh_job.settings.integration = pvr::kSegmentIntegrationNames.parse(integration, "--integration");
      mesh_job.settings.order = pvr::kDepthOrderNames.parse(order, "--order");
      mesh_job.settings.slices = pvr::kSliceUpdateNames.parse(slices, "--slices");
      mesh_job.settings.ert = job.settings.ert;
      mesh_job.settings.reference = job.settings.reference;
      pvr::run_mesh_render_job(mesh_job);
      return finish(0);
    }
    if (*render) {
      for (CLI::Option* o : mesh_only)
        if (o->count()) throw pvr::InputError(o->get_name() + " applies to tetrahedral meshes only, not to the volume " + job.dataset);
      job.settings.presence = presence == "on";
      job.settings.exponential = pvr::kExponentialModelNames.parse(exp, "--exp");
      job.settings.shading = pvr::kShadingNames.parse(shading, "--shading");
      pipeline.balance = pvr::kBalanceNames.parse(balance, "--balance");
      pipeline.compositing = pvr::parse_compositing(compositing);
      if (!(memory_cap_mib >= 0)) throw pvr::InputError("--memory-cap must be a non-negative number of MiB");
      pipeline.memory_cap_bytes = std::uint64_t(memory_cap_mib * 1024 * 1024);
      pipeline.validate();
      if (world > 1) return finish(pvr::run_pipeline_job(job, pipeline));
      pvr::run_render_job(job);  // one process: every role in one
      return finish(0);
    }
    if (*serve) return finish(pvr::run_renderer_service(pvr::parse_endpoint(connect)));
    if (*tin_cmd) {
      tin.options.feasibility = feasibility == "strong" ? pvr::Feasibility::Strong : pvr::Feasibility::Weak;
      tin.method = method == "insertion" ? pvr::TinMethod::Insertion : pvr::TinMethod::GreedyCuts;
      tin.check = !no_check;
      tin.options.keep_smaller_strong = !one_pass;
      tin.options.strict_strong = !allow_fallbacks;
      if (hierarchy.empty() == (epsilon_option->count() == 0)) {
        throw pvr::InputError("pvr tin needs one of --epsilon E or --hierarchy E1,E2,...");
      }
      if (!hierarchy.empty()) tin.hierarchy = pvr::parse_hierarchy(hierarchy);
      pvr::run_tin_job(tin);
      return finish(0);
    }
    const pvr::ImageDifference d = pvr::compare_rgb8(pvr::read_image(image_a), pvr::read_image(image_b));
    std::printf("max_abs %.6f (%.2f/255) rms %.6f psnr %.2f dB\n", d.max_abs, d.max_abs * 255, d.rms, d.psnr);
    return finish((max_abs >= 0 && d.max_abs > max_abs) ? 1 : 0);
  } catch (const pvr::InputError& e) {
    // Argument errors are found by every rank alike; rank 0 speaks for all.
    if (rank == 0) std::fprintf(stderr, "pvr: %s\n", e.what());
    return finish(2);
  } catch (const std::exception& e) {
    if (rank == 0) std::fprintf(stderr, "pvr: error: %s\n", e.what());
    return finish(1);
  }
}
