#pragma once
// What a pvrsh session's `set` options mean (Figure 42, Table 2): each option
// is a knob of the jobs' tables (frame_knobs, volume_knobs, mesh_scene_knobs,
// pipeline_knobs, ...) or one of the session's own, and updates the jobs and
// options a RENDER will use. pvrd checks them as they arrive (so `set` fails at
// once with a clear message) and the renderer applies the same options again.
#include <string>
#include <vector>

#include "pvr/irregular/mesh_render_job.hpp"
#include "pvr/net/messages.hpp"
#include "pvr/pipeline/pipeline_options.hpp"
#include "pvr/regular/volume_render_job.hpp"
#include "pvr/scenes/mesh_scene.hpp"
#include "pvr/scenes/volume_scene.hpp"

namespace pvr {

struct SessionOption {
  const char* name;  // "-dataset"
  const char* help;
};
// Every option `set` takes, sorted by name.
const std::vector<SessionOption>& session_options();

struct SessionSettings {
  VolumeRenderJob job;              // the frames, the view and (for volumes) the ray caster's knobs
  VolumePartitioning partitioning;  // for volumes: -balance content|naive, -balance-supervoxel
  MeshSceneSettings mesh;           // for meshes: -q, -field, -stride, the sweep's knobs and -balance vertices|work
  PipelineOptions pipeline;
  int nodes = 0;  // ranks for the renderer; 0: what the clusters need, or pvrd's default
  bool rle = true;
  // -keep DIR: the renderer writes the frames there, where pvrd runs, instead
  // of sending them (section 7.2.3); -discard 1 drops them (pipeline.discard).
  std::string keep_dir;
  // `-cluster X` adds clusters (Figure 42 sets rendering then compositing
  // clusters on two lines); a `-group` right after it groups those clusters.
  std::string last_cluster;
  std::size_t last_cluster_begin = 0;
  bool group_allowed = false;
};

// Applies one option; throws InputError (the settings unchanged) with a
// message in Tcl's style: bad option "-foo": must be -a, -b, or -c.
void apply_session_option(SessionSettings& s, const std::string& name, const std::string& value);
// All or nothing: on an error nothing of `options` is applied.
void apply_session_options(SessionSettings& s, const OptionList& options);

// The ranks the renderer needs for these settings, given pvrd's default.
int renderer_ranks(const SessionSettings& s, int default_ranks);

// Throws InputError when a RENDER cannot start: no dataset, no transfer function.
void check_ready_to_render(const SessionSettings& s);

// Whether the dataset is a tetrahedral mesh (a mesh file, or a PLOT3D grid with -q).
bool renders_mesh(const SessionSettings& s);
// The mesh job these settings make (the frames and view of s.job, the mesh knobs of s.mesh).
MeshRenderJob mesh_job(const SessionSettings& s);
// The volume scene's settings (the caster's knobs of s.job, the partitioning).
VolumeSceneSettings volume_scene_settings(const SessionSettings& s);

}  // namespace pvr
