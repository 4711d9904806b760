// `pvr render`: a volume (one process, or the MPI pipeline under mpirun) or a
// tetrahedral mesh; the options come from the knob tables of both kinds, and
// those of the kind not rendered are refused.
#include "pvr/commands/command.hpp"
#include "pvr/commands/knob_options.hpp"
#include "pvr/core/error.hpp"
#include "pvr/io/time_series.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/irregular/mesh_render_job.hpp"
#include "pvr/regular/volume_render_job.hpp"
#include "pvr/scenes/mesh_pipeline_job.hpp"
#include "pvr/scenes/mesh_scene.hpp"
#include "pvr/scenes/volume_pipeline_job.hpp"
#include "pvr/scenes/volume_scene.hpp"

namespace pvr {
namespace {

class RenderCommand : public Command {
 public:
  explicit RenderCommand(CLI::App& app)
      : Command(app.add_subcommand("render", "Render a regular volume or a tetrahedral mesh to image files")),
        options_(subcommand_) {
    options_.add(frame_knobs());
    options_.add(volume_scene_knobs());
    options_.add(mesh_scene_knobs(), "Tetrahedral meshes (sweep-plane ray caster)");
    const std::string mpi = "MPI pipeline (under mpirun)";
    options_.add(pipeline_knobs(), mpi);
    subcommand_->get_option("dataset")->description(
        "Volume file (" + volume_formats().extension_list() + ") or gen:blobs:SIZE; or a tetrahedral mesh (" +
        mesh_formats().extension_list() + "; .vtk: UNSTRUCTURED_GRID) or a PLOT3D XYZ file with --q; or " +
        kTimeSeriesHelp + " of either");
    // --cluster and --group are read before CLI11 (take_cluster_arguments): their order matters. Listed for --help.
    subcommand_
        ->add_option("--cluster", cluster_help_, "r,N | c[,N] | cache,1: a rendering, compositing or caching cluster")
        ->group(mpi);
    subcommand_->add_option("--group", group_help_, "After --cluster: its clusters' group numbers, e.g. 0,0,1,1")
        ->group(mpi);
  }

  int run(const CommandLine& line) override {
    const std::string dataset = options_.text("dataset");
    if (options_.given("time") && options_.given("time-values"))
      throw InputError("--time and --time-values both pick a series' steps: give one of them");
    if (options_.given("q") || is_mesh_dataset(dataset)) return render_mesh(line, dataset);
    return render_volume(line, dataset);
  }

 private:
  int render_mesh(const CommandLine& line, const std::string& dataset) {
    refuse_others(mesh_scene_knobs(), "applies to regular volumes only, not to the mesh " + dataset);
    MeshRenderJob job;
    options_.apply(frame_knobs(), job);
    MeshSceneSettings scene;
    options_.apply(mesh_scene_knobs(), scene);
    job.source = scene.source;
    job.settings = scene.render;
    const PipelineOptions pipeline = pipeline_options(line);
    if (line.world > 1) return run_mesh_pipeline_job(job, scene.balance, pipeline);
    if (!line.clusters.empty())
      throw InputError("--cluster needs mpirun: one process renders the mesh " + dataset + " alone");
    run_mesh_render_job(job);
    return 0;
  }

  int render_volume(const CommandLine& line, const std::string& dataset) {
    refuse_others(volume_scene_knobs(), "applies to tetrahedral meshes only, not to the volume " + dataset);
    VolumeRenderJob job;
    options_.apply(frame_knobs(), job);
    VolumeSceneSettings scene;
    options_.apply(volume_scene_knobs(), scene);
    job.settings = scene.render;
    const PipelineOptions pipeline = pipeline_options(line);
    if (line.world > 1) return run_volume_pipeline_job(job, scene.partitioning, pipeline);
    run_volume_render_job(job);  // one process: every role in one
    return 0;
  }

  // Options of the other kind of data are refused: those the kind's scene table lacks.
  template <class Scene>
  void refuse_others(const KnobTable<Scene>& scene, const std::string& why) const {
    std::set<std::string> names = cli_knob_names(scene);
    for (const std::string& n : cli_knob_names(frame_knobs())) names.insert(n);
    for (const std::string& n : cli_knob_names(pipeline_knobs())) names.insert(n);
    options_.refuse_others(names, why);
  }

  // The pipeline's options, alike for volumes and meshes; the clusters come from the command line.
  PipelineOptions pipeline_options(const CommandLine& line) const {
    PipelineOptions pipeline;
    options_.apply(pipeline_knobs(), pipeline);
    pipeline.clusters = line.clusters;
    pipeline.validate();
    return pipeline;
  }

  KnobOptions options_;
  std::string cluster_help_, group_help_;  // --cluster and --group are taken out before parsing; listed for --help
};

}  // namespace

std::unique_ptr<Command> add_render_command(CLI::App& app) { return std::make_unique<RenderCommand>(app); }

}  // namespace pvr
