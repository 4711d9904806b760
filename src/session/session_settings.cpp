#include "pvr/session/session_settings.hpp"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>

#include "pvr/core/error.hpp"
#include "pvr/core/image_size.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/core/strings.hpp"
#include "pvr/core/transfer_function.hpp"
#include "pvr/pipeline/cluster_layout.hpp"

namespace pvr {

std::string tcl_choice_list(const std::vector<std::string>& items) {
  if (items.size() == 2) return items[0] + " or " + items[1];
  std::string list;
  for (std::size_t i = 0; i < items.size(); ++i) list += (i ? (i + 1 == items.size() ? ", or " : ", ") : "") + items[i];
  return list;
}

namespace {

double positive_real(const std::string& name, const std::string& v, bool allow_zero = false) {
  const auto x = parse_finite_real(v);
  if (!x || *x < 0 || (!allow_zero && *x == 0)) {
    throw InputError(name + ": expected a " + (allow_zero ? "non-negative" : "positive") + " number but got \"" + v + "\"");
  }
  return *x;
}

int integer_in(const std::string& name, const std::string& v, long long lo, long long hi) {
  const auto x = parse_integer(v);
  if (!x || *x < lo || *x > hi) {
    throw InputError(name + ": expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + " but got \"" + v + "\"");
  }
  return int(*x);
}

std::string one_of(const std::string& name, const std::string& v, const std::vector<std::string>& allowed) {
  if (std::find(allowed.begin(), allowed.end(), v) != allowed.end()) return v;
  throw InputError(name + ": bad value \"" + v + "\": must be " + tcl_choice_list(allowed));
}

// One of an enum's spellings, with the Tcl-style message when it is none of them.
template <class E, std::size_t N>
E named(const std::string& name, const std::string& v, const EnumNames<E, N>& names) {
  return names.parse(one_of(name, v, names.names()), name);
}

glm::dvec3 vector3(const std::string& name, const std::string& v) {
  const auto x = parse_vector3(v);
  if (!x) throw InputError(name + ": expected X,Y,Z but got \"" + v + "\"");
  return *x;
}

using Setter = std::function<void(SessionSettings&, const std::string& name, const std::string& value)>;

// -center and -up: a look-at field, kept until -eye turns the look-at view on.
Setter look_at_field(glm::dvec3 LookAt::*field) {
  return [field](SessionSettings& s, const std::string& n, const std::string& v) {
    LookAt l = s.job.camera.look_at.value_or(LookAt{});
    l.*field = vector3(n, v);
    if (s.job.camera.look_at) s.job.camera.look_at = l;
  };
}

struct Entry {
  SessionOption option;
  Setter set;
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = [] {
    std::vector<Entry> t = {
        {{"-balance", "partition: volumes content or naive (full supervoxels or equal volume), meshes vertices or work"},
         [](SessionSettings& s, auto& n, auto& v) {
           const std::string b = one_of(n, v, {"content", "naive", "vertices", "work"});
           if (b == "vertices" || b == "work") s.mesh.balance = kMeshBalanceNames.parse(b, n);
           else s.pipeline.balance = kBalanceNames.parse(b, n);
         }},
        {{"-balance-supervoxel", "supervoxel edge the partition balances"},
         [](SessionSettings& s, auto& n, auto& v) { s.pipeline.balance_supervoxel = integer_in(n, v, 1, 1024); }},
        {{"-center", "look-at view: the point looked at, X,Y,Z"},
         look_at_field(&LookAt::center)},
        {{"-cluster", "r,N | c[,N] | cache,1 adds a cluster; clear removes them all"},
         [](SessionSettings& s, auto&, auto& v) {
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
         }},
        {{"-classification", "volumes: post (classify each sample) or preintegrated (each step from its two end scalars)"},
         [](SessionSettings& s, auto& n, auto& v) {
           s.job.settings.classification = named(n, v, kClassificationNames);
         }},
        {{"-compositing", "tree (compositing clusters), binary-swap (the rendering ranks composite) or scanlines (meshes: Ma's scheme)"},
         [](SessionSettings& s, auto& n, auto& v) {
           s.pipeline.compositing = named(n, v, kCompositingNames);
         }},
        {{"-encoding", "rle or raw: how images travel to pvrsh"},
         [](SessionSettings& s, auto& n, auto& v) { s.rle = one_of(n, v, {"rle", "raw"}) == "rle"; }},
        {{"-ert", "early ray termination opacity (1 disables)"},
         [](SessionSettings& s, auto& n, auto& v) {
           const double ert = positive_real(n, v);
           if (ert > 1) throw InputError(n + ": expected a number in (0, 1] but got \"" + v + "\"");
           s.job.settings.ert = s.mesh.render.ert = ert;
         }},
        {{"-exp", "exponential model: exact or taylor"},
         [](SessionSettings& s, auto& n, auto& v) {
           s.job.settings.exponential = named(n, v, kExponentialModelNames);
         }},
        {{"-eye", "look-at view: the eye X,Y,Z (empty: the rotation's view)"},
         [](SessionSettings& s, auto& n, auto& v) {
           if (v.empty()) {
             s.job.camera.look_at.reset();
             return;
           }
           LookAt l = s.job.camera.look_at.value_or(LookAt{});
           l.eye = vector3(n, v);
           s.job.camera.look_at = l;
         }},
        {{"-frames-in-flight", "most frames requested and not yet done"},
         [](SessionSettings& s, auto& n, auto& v) { s.pipeline.frames_in_flight = integer_in(n, v, 1, 1024); }},
        {{"-group", "after -cluster: its clusters' group numbers, e.g. 0,0,1,1"},
         [](SessionSettings& s, auto& n, auto& v) {
           if (!s.group_allowed) throw InputError(n + ": must follow a -cluster option in the same set command");
           const std::vector<ClusterSpec> grouped = parse_cluster_option(s.last_cluster, v);
           s.pipeline.clusters.resize(s.last_cluster_begin);
           s.pipeline.clusters.insert(s.pipeline.clusters.end(), grouped.begin(), grouped.end());
           s.group_allowed = false;
         }},
        {{"-imagesz", "image size X,Y in pixels"},
         [](SessionSettings& s, auto& n, auto& v) {
           const ImageSize size = parse_image_size(v, n);
           s.job.width = size.width;
           s.job.height = size.height;
         }},
        {{"-memory-cap", "data memory per rendering rank, MiB (0: no cap)"},
         [](SessionSettings& s, auto& n, auto& v) {
           s.pipeline.memory_cap_bytes = std::uint64_t(positive_real(n, v, true) * 1024 * 1024);
         }},
        {{"-nodes", "ranks of the renderer (0: what the clusters need, or pvrd's --np)"},
         [](SessionSettings& s, auto& n, auto& v) { s.nodes = integer_in(n, v, 0, 100000); }},
        {{"-perspective", "vertical field of view in degrees; 0 is orthographic"},
         [](SessionSettings& s, auto& n, auto& v) {
           const double fov = positive_real(n, v, true);
           if (fov >= 180) throw InputError(n + ": the field of view must be below 180 degrees, got \"" + v + "\"");
           s.job.camera.projection = fov > 0 ? Projection::Perspective : Projection::Orthographic;
           if (fov > 0) s.job.camera.fov_degrees = fov;
         }},
        {{"-presence", "PARC presence acceleration: on or off"},
         [](SessionSettings& s, auto& n, auto& v) { s.job.settings.presence = one_of(n, v, {"on", "off"}) == "on"; }},
        {{"-ray-packets", "pre-integrated unshaded rays eight at a time (AVX2 builds): on or off"},
         [](SessionSettings& s, auto& n, auto& v) { s.job.settings.ray_packets = one_of(n, v, {"on", "off"}) == "on"; }},
        {{"-reference", "high-accuracy reference mode: on or off"},
         [](SessionSettings& s, auto& n, auto& v) {
           s.job.settings.reference = s.mesh.render.reference = one_of(n, v, {"on", "off"}) == "on";
         }},
        {{"-shading", "none, phong or phong-sobel"},
         [](SessionSettings& s, auto& n, auto& v) {
           s.job.settings.shading = named(n, v, kShadingNames);
         }},
        {{"-step", "sample step in voxels"},
         [](SessionSettings& s, auto& n, auto& v) { s.job.settings.step = positive_real(n, v); }},
        {{"-supervoxel", "supervoxel edge in voxels"},
         [](SessionSettings& s, auto& n, auto& v) { s.job.settings.supervoxel = integer_in(n, v, 1, 1024); }},
        {{"-tf", "transfer function: a file on the renderer's machine, or a list {s r g b o} ..."},
         [](SessionSettings& s, auto&, auto& v) {
           (void)load_transfer_function(v);
           s.job.tf = v;
         }},
        {{"-tokens", "sub-images a child may send ahead of its parent"},
         [](SessionSettings& s, auto& n, auto& v) { s.pipeline.tokens = integer_in(n, v, 1, 1024); }},
        {{"-up", "look-at view: the up direction X,Y,Z"},
         look_at_field(&LookAt::up)},
        {{"-voxels", "stored, or u16: float volumes sampled from a 16-bit copy"},
         [](SessionSettings& s, auto& n, auto& v) { s.job.settings.voxels = named(n, v, kVoxelPrecisionNames); }},
        {{"-zoom", "magnification (1 frames the volume's bounding sphere)"},
         [](SessionSettings& s, auto& n, auto& v) { s.job.camera.zoom = positive_real(n, v); }},
        {{"-field", "PLOT3D quantity of the -q file: density, pressure, velocity, x-momentum, y-momentum, z-momentum or energy"},
         [](SessionSettings& s, auto& n, auto& v) {
           s.mesh.field = one_of(n, v, {"density", "pressure", "velocity", "x-momentum", "y-momentum", "z-momentum", "energy"});
         }},
        {{"-integration", "meshes: per-segment integration, exact, midpoint or preintegrated"},
         [](SessionSettings& s, auto& n, auto& v) { s.mesh.render.integration = named(n, v, kSegmentIntegrationNames); }},
        {{"-order", "meshes: depth order along a scanline, incremental, coherent or tree"},
         [](SessionSettings& s, auto& n, auto& v) { s.mesh.render.order = named(n, v, kDepthOrderNames); }},
        {{"-q", "PLOT3D Q file on the renderer's machine: -dataset is its XYZ grid (empty: not PLOT3D)"},
         [](SessionSettings& s, auto&, auto& v) { s.mesh.q_file = trim(v); }},
        {{"-slices", "meshes: scanline to scanline by buckets, sweep or lockstep"},
         [](SessionSettings& s, auto& n, auto& v) { s.mesh.render.slices = named(n, v, kSliceUpdateNames); }},
        {{"-stride", "PLOT3D: keep every Nth grid line"},
         [](SessionSettings& s, auto& n, auto& v) { s.mesh.stride = integer_in(n, v, 1, 1 << 20); }},
        {{"-threads", "meshes: threads of each rendering rank (0: all cores)"},
         [](SessionSettings& s, auto& n, auto& v) { s.mesh.render.threads = integer_in(n, v, 0, 4096); }},
        {{"-unit-length", "meshes: world length of one opacity unit (0: bounding-box diagonal / 100)"},
         [](SessionSettings& s, auto& n, auto& v) { s.mesh.render.unit_length = positive_real(n, v, true); }},
        {{"-array", "VTK XML files (.vti .pvti .vtu .pvtu): the point-data array to render (\"\": the active scalars)"},
         [](SessionSettings& s, auto&, auto& v) { s.job.array = trim(v); }},
        {{"-dataset", "volume or tetrahedral mesh file on the renderer's machine (a PLOT3D grid with -q, VTK XML .vti .pvti .vtu .pvtu), or gen:blobs:SIZE"},
         [](SessionSettings& s, auto& n, auto& v) {
           if (trim(v).empty()) throw InputError(n + ": expected a file name or gen:blobs:SIZE but got \"\"");
           s.job.dataset = v;
         }},
    };
    std::sort(t.begin(), t.end(), [](const Entry& a, const Entry& b) { return std::string(a.option.name) < b.option.name; });
    return t;
  }();
  return table;
}

}  // namespace

const std::vector<SessionOption>& session_options() {
  static const std::vector<SessionOption> names = [] {
    std::vector<SessionOption> out;
    for (const Entry& e : entries()) out.push_back(e.option);
    return out;
  }();
  return names;
}

void apply_session_option(SessionSettings& s, const std::string& name, const std::string& value) {
  for (const Entry& e : entries()) {
    if (name != e.option.name) continue;
    SessionSettings changed = s;
    if (name != "-group") changed.group_allowed = name == "-cluster" ? changed.group_allowed : false;
    e.set(changed, name, value);
    s = std::move(changed);
    return;
  }
  std::vector<std::string> names;
  for (const Entry& e : entries()) names.push_back(e.option.name);
  throw InputError("bad option \"" + name + "\": must be " + tcl_choice_list(names));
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
  if (s.mesh.stride != 1 && s.mesh.q_file.empty()) throw InputError("-stride applies to PLOT3D grids (with -q) only");
}

bool renders_mesh(const SessionSettings& s) { return !s.mesh.q_file.empty() || is_mesh_dataset(s.job.dataset); }

MeshRenderJob mesh_job(const SessionSettings& s) {
  MeshRenderJob job;
  static_cast<FrameJob&>(job) = s.job;
  job.q_file = s.mesh.q_file;
  job.field = s.mesh.field;
  job.stride = s.mesh.stride;
  job.settings = s.mesh.render;
  return job;
}

}  // namespace pvr
