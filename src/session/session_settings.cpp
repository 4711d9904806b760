#include "pvr/session/session_settings.hpp"

#include <algorithm>
#include <map>

#include "pvr/core/error.hpp"
#include "pvr/core/strings.hpp"
#include "pvr/pipeline/cluster_layout.hpp"

namespace pvr {
namespace {

// -cluster X adds clusters; `clear` (or nothing) removes them all. A -group
// right after it, in the same set command, groups the clusters it added.
Knob<SessionSettings> cluster_knob() {
  Knob<SessionSettings> k = other_knob<SessionSettings>(
      {.name = "cluster", .help = "r,N | c[,N] | cache,N adds a cluster; clear removes them all", .places = kSession});
  k.set = [](SessionSettings& s, const std::string& v, const Spelling&) {
    if (v == "clear" || v.empty()) {
      s.pipeline.clusters.clear();
      s.group_allowed = false;
      return;
    }
    const std::vector<ClusterSpec> added = parse_cluster_option(v, std::nullopt);
    s.last_cluster = v;
    s.last_cluster_begin = s.pipeline.clusters.size();
    s.pipeline.clusters.insert(s.pipeline.clusters.end(), added.begin(), added.end());
    s.group_allowed = true;
  };
  return k;
}

Knob<SessionSettings> group_knob() {
  Knob<SessionSettings> k = other_knob<SessionSettings>(
      {.name = "group", .help = "after -cluster: its clusters' group numbers, e.g. 0,0,1,1", .places = kSession});
  k.set = [](SessionSettings& s, const std::string& v, const Spelling& sp) {
    if (!s.group_allowed) throw InputError(sp.option + ": must follow a -cluster option in the same set command");
    const std::vector<ClusterSpec> grouped = parse_cluster_option(s.last_cluster, v);
    s.pipeline.clusters.resize(s.last_cluster_begin);
    s.pipeline.clusters.insert(s.pipeline.clusters.end(), grouped.begin(), grouped.end());
    s.group_allowed = false;
  };
  return k;
}

// Every knob a session takes: the job's, the volume caster's and partitioning's,
// the mesh scene's and the pipeline's (their tables), and the session's own.
const KnobTable<SessionSettings>& session_knobs() {
  static const KnobTable<SessionSettings> table = [] {
    KnobTable<SessionSettings> t;
    t.lift(
        frame_knobs(), [](auto& s) -> auto& { return s.job; });
    t.lift(
        volume_knobs(), [](auto& s) -> auto& { return s.job.settings; });
    t.lift(volume_partitioning_knobs(), &SessionSettings::partitioning);
    t.lift(mesh_scene_knobs(), &SessionSettings::mesh);
    t.lift(pipeline_knobs(), &SessionSettings::pipeline);
    t.add(integer_knob<SessionSettings>({.name = "nodes",
                                         .help = "ranks of the renderer (0: what the clusters need, or pvrd's --np)",
                                         .places = kSession},
                                        &SessionSettings::nodes, 0, 100000));
    t.add(boolean_knob<SessionSettings>(
        {.name = "encoding", .help = "rle or raw: how images travel to pvrsh", .places = kSession},
        &SessionSettings::rle, {"rle", "raw"}));
    t.add(text_knob<SessionSettings>(
        {.name = "keep",
         .help = "a folder where pvrd runs: the frames are written there (frame_NNNNN.png), not sent (\"\": sent)",
         .places = kSession},
        &SessionSettings::keep_dir, [](const std::string& v, const Spelling&) { return trim(v); }));
    t.add(cluster_knob());
    t.add(group_knob());
    return t;
  }();
  return table;
}

// One `set` option: the knobs of every table that names it (-ert sets both
// casters'; -balance goes to the volume's or the mesh's by its value).
struct Entry {
  SessionOption option;
  std::vector<const Knob<SessionSettings>*> knobs;
  std::string help;
};

const std::map<std::string, Entry>& entries() {
  static const std::map<std::string, Entry> table = [] {
    std::map<std::string, Entry> out;
    for (const Knob<SessionSettings>& k : session_knobs().knobs()) {
      if (!k.in(kSession)) continue;
      Entry& e = out[k.option(true)];
      e.knobs.push_back(&k);
      if (e.help.find(k.help) != std::string::npos) continue;
      if (!e.help.empty()) e.help += "; ";
      e.help += k.help;
    }
    for (auto& [name, e] : out) e.option = {name.c_str(), e.help.c_str()};
    return out;
  }();
  return table;
}

void set_entry(SessionSettings& s, const Entry& e, const std::string& value) {
  const Spelling spelling{e.option.name, true};
  const bool choices = std::all_of(e.knobs.begin(), e.knobs.end(), [](const Knob<SessionSettings>* k) {
    return k->kind == KnobKind::Choice || k->kind == KnobKind::Boolean;
  });
  if (e.knobs.size() > 1 && choices) {  // the knobs whose spelling it is (-balance: one; -reference: both)
    std::vector<std::string> all;
    bool taken = false;
    for (const Knob<SessionSettings>* k : e.knobs) {
      if (std::find(k->choices.begin(), k->choices.end(), value) != k->choices.end())
        k->set(s, value, spelling), taken = true;
      for (const std::string& c : k->choices)
        if (std::find(all.begin(), all.end(), c) == all.end()) all.push_back(c);
    }
    if (!taken) throw spelling.refuse_choice(all, value);
    return;
  }
  for (const Knob<SessionSettings>* k : e.knobs) k->set(s, value, spelling);
}

}  // namespace

const std::vector<SessionOption>& session_options() {
  static const std::vector<SessionOption> names = [] {
    std::vector<SessionOption> out;
    for (const auto& [name, e] : entries()) out.push_back(e.option);
    return out;
  }();
  return names;
}

void apply_session_option(SessionSettings& s, const std::string& name, const std::string& value) {
  const auto it = entries().find(name);
  if (it == entries().end()) {
    std::vector<std::string> names;
    for (const auto& [n, e] : entries()) names.push_back(n);
    throw InputError("bad option \"" + name + "\": must be " + tcl_choice_list(names));
  }
  SessionSettings changed = s;
  if (name != "-group") changed.group_allowed = name == "-cluster" ? changed.group_allowed : false;
  set_entry(changed, it->second, value);
  s = std::move(changed);
}

void apply_session_options(SessionSettings& s, const OptionList& options) {
  SessionSettings changed = s;
  for (const auto& [name, value] : options) apply_session_option(changed, name, value);
  changed.group_allowed = false;  // -group belongs to a -cluster of the same set command
  s = std::move(changed);
}

int renderer_ranks(const SessionSettings& s, int default_ranks) {
  if (s.nodes > 0) return s.nodes;
  const int needed = ranks_needed(s.pipeline.clusters);
  return needed > 0 ? needed : std::max(1, default_ranks);
}

void check_ready_to_render(const SessionSettings& s) {
  if (s.job.dataset.empty()) throw InputError("no dataset: set -dataset first");
  if (s.job.tf.empty()) throw InputError("no transfer function: set -tf first");
  if (s.mesh.source.stride != 1 && s.mesh.source.q_file.empty())
    throw InputError("-stride applies to PLOT3D grids (with -q) only");
}

bool renders_mesh(const SessionSettings& s) { return !s.mesh.source.q_file.empty() || is_mesh_dataset(s.job.dataset); }

MeshRenderJob mesh_job(const SessionSettings& s) {
  MeshRenderJob job;
  static_cast<FrameJob&>(job) = s.job;
  job.source = s.mesh.source;
  job.settings = s.mesh.render;
  return job;
}

VolumeSceneSettings volume_scene_settings(const SessionSettings& s) { return {s.job.settings, s.partitioning}; }

}  // namespace pvr
