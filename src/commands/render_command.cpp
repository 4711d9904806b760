// `pvr render`: a volume (one process, or the MPI pipeline under mpirun) or a
// tetrahedral mesh; the flags of the other kind are refused.
#include "pvr/commands/command.hpp"
#include "pvr/core/error.hpp"
#include "pvr/core/image_size.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/irregular/mesh_render_job.hpp"
#include "pvr/regular/render_job.hpp"
#include "pvr/scenes/mesh_pipeline_job.hpp"
#include "pvr/scenes/volume_pipeline_job.hpp"

namespace pvr {
namespace {

glm::dvec3 parse_vector(const std::string& text, const std::string& option) {
  const auto v = parse_vector3(text);
  if (!v) throw InputError(option + ": expected X,Y,Z, found '" + text + "'");
  return *v;
}

class RenderCommand : public Command {
 public:
  explicit RenderCommand(CLI::App& app)
      : Command(app.add_subcommand("render", "Render a regular volume or a tetrahedral mesh to image files")) {
    subcommand_->add_option("dataset", job_.dataset,
                       "Volume file (.slc .nrrd .nhdr .mhd .mha .vtk .vti .pvti) or gen:blobs:SIZE; or a tetrahedral mesh "
                       "(.tet .node/.ele, .vtk UNSTRUCTURED_GRID, .vtu .pvtu) or a PLOT3D XYZ file with --q")->required();
    subcommand_->add_option("--array", job_.array, "VTK XML files: the point-data array to render (default: the active scalars, else the first one-component array)");
    subcommand_->add_option("--tf", job_.tf, "Transfer function file, or an inline list \"{s r g b o} ...\"")->required();
    subcommand_->add_option("--size", size_, "Image size WxH")->capture_default_str();
    subcommand_->add_option("--out", job_.out_pattern, "Output path, printf-style frame number (out/f%03d.png); .png or .exr")->required();
    subcommand_->add_option("--rotate", rotate_, "Rotation axis and frames: X,Y,Z S,E:N")->expected(2);
    regular_only_.push_back(subcommand_->add_option("--step", job_.settings.step, "Sample step in voxels")->capture_default_str());
    regular_only_.push_back(subcommand_->add_option("--presence", presence_, "PARC presence acceleration")->check(CLI::IsMember({"on", "off"}))->capture_default_str());
    regular_only_.push_back(subcommand_->add_option("--supervoxel", job_.settings.supervoxel, "Supervoxel edge in voxels")->capture_default_str());
    regular_only_.push_back(subcommand_->add_option("--exp", exp_, "Exponential model")->check(CLI::IsMember(kExponentialModelNames.names()))->capture_default_str());
    subcommand_->add_option("--ert", job_.settings.ert, "Early ray termination opacity (1 disables)")->capture_default_str();
    regular_only_.push_back(subcommand_->add_option("--classification", classification_,
                                                    "post (classify each sample) or preintegrated (each step from the scalars at its two ends)")
                                ->check(CLI::IsMember(kClassificationNames.names()))->capture_default_str());
    regular_only_.push_back(subcommand_->add_option("--ray-packets", ray_packets_,
                                                    "Pre-integrated unshaded rays eight at a time (AVX2 builds); off: one at a time")
                                ->check(CLI::IsMember({"on", "off"}))->capture_default_str());
    regular_only_.push_back(subcommand_->add_option("--voxels", voxels_,
                                                    "stored, or u16: a float volume sampled from a 16-bit copy quantized over its range")
                                ->check(CLI::IsMember(kVoxelPrecisionNames.names()))->capture_default_str());
    regular_only_.push_back(subcommand_->add_option("--shading", shading_, "Shading model")->check(CLI::IsMember(kShadingNames.names()))->capture_default_str());
    subcommand_->add_option("--perspective", fov_, "Perspective projection with this vertical field of view (degrees)");
    subcommand_->add_option("--zoom", job_.camera.zoom, "Magnification (1 frames the volume's bounding sphere)")->capture_default_str();
    subcommand_->add_option("--eye", eye_, "Look-at view: eye position X,Y,Z (replaces the rotation's view)");
    subcommand_->add_option("--center", center_, "Look-at view: point looked at")->capture_default_str();
    subcommand_->add_option("--up", up_, "Look-at view: up direction")->capture_default_str();
    subcommand_->add_flag("--reference", job_.settings.reference, "High-accuracy reference mode");
    subcommand_->add_option("--stats", job_.stats_path, "Write per-frame statistics as JSON");
    subcommand_->add_flag("--quiet", job_.quiet, "No progress line or summary");
    auto* mesh_options = "Tetrahedral meshes (sweep-plane ray caster)";
    mesh_only_.push_back(subcommand_->add_option("--q", mesh_job_.q_file, "PLOT3D Q file: the dataset is a PLOT3D XYZ grid")->group(mesh_options));
    mesh_only_.push_back(subcommand_->add_option("--field", mesh_job_.field, "PLOT3D quantity")
        ->check(CLI::IsMember({"density", "pressure", "velocity", "x-momentum", "y-momentum", "z-momentum", "energy"}))
        ->capture_default_str()->group(mesh_options));
    mesh_only_.push_back(subcommand_->add_option("--stride", mesh_job_.stride, "PLOT3D: keep every Nth grid line (a coarser mesh)")
        ->capture_default_str()->group(mesh_options));
    mesh_only_.push_back(subcommand_->add_option("--integration", integration_, "Per-segment integration: exact, midpoint or preintegrated")
        ->check(CLI::IsMember(kSegmentIntegrationNames.names()))->capture_default_str()->group(mesh_options));
    mesh_only_.push_back(subcommand_->add_option("--order", order_, "Depth order along a scanline: incremental (reused pixel to pixel), coherent (and scanline to scanline) or tree (balanced tree)")
        ->check(CLI::IsMember(kDepthOrderNames.names()))->capture_default_str()->group(mesh_options));
    mesh_only_.push_back(subcommand_->add_option("--slices", slices_,
                                           "Scanline to scanline: buckets (each tetrahedron filed under its first scanline), sweep (events), or lockstep (events vs. rebuilding the slice, whichever is first)")
        ->check(CLI::IsMember(kSliceUpdateNames.names()))->capture_default_str()->group(mesh_options));
    mesh_only_.push_back(subcommand_->add_option("--threads", mesh_job_.settings.threads, "Threads (bands of scanlines); 0: all cores")
        ->capture_default_str()->group(mesh_options));
    mesh_only_.push_back(subcommand_->add_option("--unit-length", mesh_job_.settings.unit_length,
                                           "World length of one opacity unit (0: bounding-box diagonal / 100)")
        ->capture_default_str()->group(mesh_options));
    mesh_only_.push_back(subcommand_->add_option("--scanline-stats", mesh_job_.scanline_path,
                                           "CSV per scanline: active tetrahedra and edges, segments, events, seconds")->group(mesh_options));
    auto* mpi_options = "MPI pipeline (under mpirun)";
    subcommand_->add_option("--balance", balance_,
                            "Partition: volumes content (full supervoxels, the default) or naive (equal volume); meshes "
                            "vertices (the default) or work (estimated sweep work)")->group(mpi_options);
    regular_only_.push_back(subcommand_->add_option("--balance-supervoxel", pipeline_.balance_supervoxel, "Supervoxel edge the partition balances")
        ->capture_default_str()->group(mpi_options));
    subcommand_->add_option("--compositing", compositing_,
                                              "tree (compositing ranks, the BSP tree's shape) or binary-swap (the renderers swap halves)")
        ->check(CLI::IsMember(kCompositingNames.names()))->capture_default_str()->group(mpi_options);
    subcommand_->add_option("--tokens", pipeline_.tokens, "Sub-images a child may send ahead of its parent")
        ->capture_default_str()->group(mpi_options);
    subcommand_->add_option("--frames-in-flight", pipeline_.frames_in_flight, "Most frames requested and not yet done")
        ->capture_default_str()->group(mpi_options);
    subcommand_->add_option("--memory-cap", memory_cap_mib_, "Data memory per rendering rank, MiB (0: no cap)")->group(mpi_options);
    subcommand_->add_flag("--discard", pipeline_.discard, "The collector drops frames (performance runs)")->group(mpi_options);
    // --cluster and --group are read before CLI11 (take_cluster_arguments); listed here for --help.
    subcommand_->add_option("--cluster", cluster_help_, "r,N | c[,N] | cache,1: a rendering, compositing or caching cluster")->group(mpi_options);
    subcommand_->add_option("--group", group_help_, "After --cluster: its clusters' group numbers, e.g. 0,0,1,1")->group(mpi_options);
  }

  int run(const CommandLine& line) override {
    // The image and the view, alike for volumes and meshes.
    const ImageSize size = parse_image_size(size_, "--size");
    job_.width = size.width;
    job_.height = size.height;
    if (!rotate_.empty()) job_.rotation = parse_rotation(rotate_[0], rotate_[1]);
    if (subcommand_->count("--perspective")) {
      job_.camera.projection = Projection::Perspective;
      job_.camera.fov_degrees = fov_;
    }
    if (!eye_.empty()) {
      job_.camera.look_at = LookAt{parse_vector(eye_, "--eye"), parse_vector(center_, "--center"), parse_vector(up_, "--up")};
    }
    if (!mesh_job_.q_file.empty() || is_mesh_dataset(job_.dataset)) return render_mesh(line);
    return render_volume(line);
  }

 private:
  int render_mesh(const CommandLine& line) {
    for (CLI::Option* o : regular_only_)
      if (o->count()) throw InputError(o->get_name() + " applies to regular volumes only, not to the mesh " + job_.dataset);
    static_cast<FrameJob&>(mesh_job_) = job_;  // the shared part, as parsed
    mesh_job_.settings.integration = kSegmentIntegrationNames.parse(integration_, "--integration");
    mesh_job_.settings.order = kDepthOrderNames.parse(order_, "--order");
    mesh_job_.settings.slices = kSliceUpdateNames.parse(slices_, "--slices");
    mesh_job_.settings.ert = job_.settings.ert;
    mesh_job_.settings.reference = job_.settings.reference;
    const MeshBalance balance = kMeshBalanceNames.parse(balance_.empty() ? "vertices" : balance_, "--balance");
    const PipelineOptions pipeline = pipeline_options(line);
    if (line.world > 1) return run_mesh_pipeline_job(mesh_job_, balance, pipeline);
    if (!line.clusters.empty()) throw InputError("--cluster needs mpirun: one process renders the mesh " + job_.dataset + " alone");
    run_mesh_render_job(mesh_job_);
    return 0;
  }

  // The pipeline's flags, alike for volumes and meshes.
  PipelineOptions pipeline_options(const CommandLine& line) const {
    PipelineOptions pipeline = pipeline_;
    pipeline.clusters = line.clusters;
    pipeline.compositing = parse_compositing(compositing_);
    if (!(memory_cap_mib_ >= 0)) throw InputError("--memory-cap must be a non-negative number of MiB");
    pipeline.memory_cap_bytes = std::uint64_t(memory_cap_mib_ * 1024 * 1024);
    pipeline.validate();
    return pipeline;
  }

  int render_volume(const CommandLine& line) {
    for (CLI::Option* o : mesh_only_)
      if (o->count()) throw InputError(o->get_name() + " applies to tetrahedral meshes only, not to the volume " + job_.dataset);
    job_.settings.presence = presence_ == "on";
    job_.settings.ray_packets = ray_packets_ == "on";
    job_.settings.exponential = kExponentialModelNames.parse(exp_, "--exp");
    job_.settings.shading = kShadingNames.parse(shading_, "--shading");
    job_.settings.classification = kClassificationNames.parse(classification_, "--classification");
    job_.settings.voxels = kVoxelPrecisionNames.parse(voxels_, "--voxels");
    PipelineOptions pipeline = pipeline_options(line);
    pipeline.balance = kBalanceNames.parse(balance_.empty() ? "content" : balance_, "--balance");
    if (line.world > 1) return run_pipeline_job(job_, pipeline);
    run_render_job(job_);  // one process: every role in one
    return 0;
  }

  RenderJob job_;
  MeshRenderJob mesh_job_;
  PipelineOptions pipeline_;  // the flags; the clusters come from the command line
  std::string size_ = "512x512", presence_ = "on", ray_packets_ = "on", exp_ = "exact", shading_ = "none", classification_ = "post",
              voxels_ = "stored";
  std::vector<std::string> rotate_;
  std::string eye_, center_ = "0,0,0", up_ = "0,1,0";
  double fov_ = 0;
  std::string integration_ = "exact", order_ = "incremental", slices_ = "buckets";
  std::string balance_, compositing_ = "tree";
  double memory_cap_mib_ = 0;
  std::string cluster_help_, group_help_;  // --cluster and --group are taken out before parsing; listed for --help
  std::vector<CLI::Option*> regular_only_, mesh_only_;
};

}  // namespace

std::unique_ptr<Command> add_render_command(CLI::App& app) { return std::make_unique<RenderCommand>(app); }

}  // namespace pvr
