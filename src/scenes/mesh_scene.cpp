#include "pvr/scenes/mesh_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pvr/core/error.hpp"
#include "pvr/io/time_series.hpp"
#include "pvr/irregular/mesh_render_job.hpp"
#include "pvr/irregular/parallel/stencils.hpp"
#include "pvr/irregular/sweep/mesh_camera.hpp"
#include "pvr/irregular/sweep/sweep_caster.hpp"
#include "pvr/pipeline/compositing_strategy.hpp"

namespace pvr {
namespace {

TetMesh read_mesh(const FrameJob& job, const MeshSceneSettings& s) {
  return load_job_mesh(job.dataset, job.time, job.array, s.source);
}

// The views Balance "work" weighs the vertices in: up to 8 of the animation's frames, evenly spread.
std::vector<MeshCamera> balance_views(const TetMesh& mesh, const FrameJob& job) {
  constexpr std::size_t kMostViews = 8;
  const std::vector<double> angles = job.rotation.angles();
  std::vector<MeshCamera> views;
  const std::size_t n = std::max<std::size_t>(1, std::min(kMostViews, angles.size()));
  for (std::size_t i = 0; i < n; ++i) {
    CameraSpec spec = job.camera;
    spec.rotation_axis = job.rotation.axis;
    spec.rotation_degrees = angles.empty() ? 0.0 : angles[i * angles.size() / n];
    views.emplace_back(mesh, spec, job.width, job.height);
  }
  return views;
}

// A region's stencils on the wire: the band, then each row that has any:
// row, count, and per stencil x - band.x0 (16 bits), w0, w1 and RGBA (floats).
constexpr std::size_t kStencilWireBytes = 2 + 6 * 4;

std::vector<std::uint8_t> encode_stencils(const StencilBand& band) {
  ByteWriter w;
  w.put(band.rect);
  std::uint32_t rows = 0;
  for (const auto& r : band.rows) rows += !r.empty();
  w.put(rows);
  for (std::size_t i = 0; i < band.rows.size(); ++i) {
    const auto& row = band.rows[i];
    if (row.empty()) continue;
    w.put<std::int32_t>(band.rect.y0 + int(i)).put<std::uint32_t>(std::uint32_t(row.size()));
    for (const Stencil& s : row) {
      w.put<std::uint16_t>(std::uint16_t(s.x - band.rect.x0)).put(s.w0).put(s.w1);
      w.put(s.colour.r).put(s.colour.g).put(s.colour.b).put(s.colour.a);
    }
  }
  return std::move(w.bytes());
}

StencilBand decode_stencils(const std::vector<std::uint8_t>& bytes, PixelRect band, int from) {
  const std::string what = "stencils from leaf " + std::to_string(from) + ": ";
  ByteReader r(bytes);
  const PixelRect rect = r.get<PixelRect>();
  if (rect.x0 != band.x0 || rect.x1 != band.x1 || rect.y0 != band.y0 || rect.y1 != band.y1) {
    throw Error(what + "for another band of rows");
  }
  StencilBand out(band);
  const auto rows = r.get<std::uint32_t>();
  if (rows > std::uint32_t(band.height())) throw Error(what + "more rows than the band has");
  int last_row = band.y0 - 1;
  for (std::uint32_t i = 0; i < rows; ++i) {
    const int y = r.get<std::int32_t>();
    const auto n = r.get<std::uint32_t>();
    if (y <= last_row || y >= band.y1)
      throw Error(what + "row " + std::to_string(y) + " out of order or outside the band");
    last_row = y;
    if (n > r.remaining() / kStencilWireBytes) throw Error(what + "row " + std::to_string(y) + " is cut short");
    auto& row = out.rows[std::size_t(y - band.y0)];
    row.resize(n);
    for (Stencil& s : row) {
      s.x = band.x0 + r.get<std::uint16_t>();
      s.w0 = r.get<float>();
      s.w1 = r.get<float>();
      s.colour = {r.get<float>(), r.get<float>(), r.get<float>(), r.get<float>()};
      if (s.x >= band.x1 || !std::isfinite(s.w0) || !std::isfinite(s.w1) ||
          !(s.colour.a >= 0.0f && s.colour.a <= 1.0f)) {
        throw Error(what + "a stencil outside the band or with non-finite depth or opacity");
      }
    }
  }
  if (r.remaining() != 0) throw Error(what + std::to_string(r.remaining()) + " bytes too many");
  return out;
}

}  // namespace

const KnobTable<MeshSceneSettings>& mesh_scene_knobs() {
  using S = MeshSceneSettings;
  static const KnobTable<S> table = [] {
    KnobTable<S> t;
    t.lift(mesh_source_knobs(), &S::source);
    t.lift(mesh_knobs(), &S::render);
    t.add(choice_knob<S>(
        {.name = "balance", .help = "meshes vertices (the default) or work (estimated sweep work)", .stats = "balance"},
        &S::balance, kMeshBalanceNames));
    return t;
  }();
  return table;
}

MeshScene::MeshScene(const MeshSceneSettings& settings, std::shared_ptr<const TetMesh> mesh)
    : settings_(settings), mesh_(std::move(mesh)) {}

void MeshScene::validate() const {
  mesh_scene_knobs().check(settings_);
  if (settings_.render.reference) {
    throw InputError("--reference (the naive caster) renders in one process only; run it without mpirun");
  }
}

std::unique_ptr<Scene> MeshScene::decode(ByteReader& r) {
  MeshSceneSettings s;
  mesh_scene_knobs().decode(r, s);
  return std::make_unique<MeshScene>(s);
}

// A .pvtu: the pieces' points, a position shared by pieces counted once, cut
// by the vertex balance; the rendering ranks read their own tetrahedra.
ScenePartition MeshScene::partition_pieces(const FrameJob& job, const std::vector<int>& leaves) {
  if (settings_.balance == MeshBalance::Work) {
    throw InputError(job.dataset +
                     ": --balance work weighs every tetrahedron on the data-reading rank; a .pvtu read in place "
                     "is balanced by its vertices (--balance vertices)");
  }
  pieces_ = std::make_shared<const VtkMeshIndex>(read_vtk_mesh_index(job.dataset, job.array));
  PieceReads reads;
  VtkMeshPoints gathered = read_vtk_mesh_points(*pieces_, &reads);
  piece_boxes_ = std::move(gathered.piece_boxes);
  TetMesh points;  // positions only: what the cuts balance
  points.description = job.dataset;
  points.positions = std::move(gathered.distinct);
  if (points.positions.empty()) throw input_error(job.dataset, "its pieces hold no points");
  points.lo = points.hi = points.positions[0];
  for (const glm::dvec3& p : points.positions) points.lo = glm::min(points.lo, p), points.hi = glm::max(points.hi, p);
  reads_ = {{"index", pieces_->path},
            {"pieces_read", reads.files},
            {"bytes_read", reads.bytes},
            {"why", "the vertex balance needs every piece's points"}};
  unit_length_ = settings_.render.unit_length > 0 ? settings_.render.unit_length : default_unit_length(points);
  // The pre-integration table's length: the mean spacing of the vertices (the
  // whole mesh's edges are not read here).
  const glm::dvec3 e = points.hi - points.lo;
  table_length_ = std::cbrt(std::max(e.x, 1e-300) * std::max(e.y, 1e-300) * std::max(e.z, 1e-300) /
                            double(points.positions.size()));
  if (!(table_length_ > 0) || !std::isfinite(table_length_))
    table_length_ = glm::length(e) > 0 ? glm::length(e) / 100 : 1.0;
  partitions_.clear();
  ScenePartition p;
  for (int n : leaves) {
    partitions_.push_back(partition_mesh(points, n));
    MeshPartition& mp = partitions_.back();
    // The leaves' vertex counts (their tetrahedra are not known here).
    for (const glm::dvec3& v : points.positions) {
      for (int node = mp.tree.leaves[std::size_t(mp.locator.leaf_of(v))]; node >= 0;
           node = mp.tree.nodes[std::size_t(node)].parent) {
        ++mp.tree.nodes[std::size_t(node)].vertices;
      }
    }
    p.dims = mp.dims, p.spacing = mp.spacing, p.centre = mp.centre;
    p.trees.push_back(mp.tree);
  }
  return p;
}

ScenePartition MeshScene::partition(const FrameJob& job, const TransferFunction&, const std::vector<int>& leaves,
                                    const PipelineOptions& options) {
  if (!mesh_ && settings_.source.q_file.empty() && is_vtk_piece_index(job.dataset))
    return partition_pieces(job, leaves);
  pieces_.reset();
  series_ = is_time_series(job.dataset);
  scalars_only_ = false;  // the renderers get their whole sub-meshes
  if (!mesh_) {
    mesh_ = std::make_shared<const TetMesh>(read_mesh(job, settings_));
    if (!job.quiet && mesh_->repaired_orientations) {
      std::fprintf(stderr, "pvr: warning: %s: %zu inverted tetrahedra were reoriented\n", job.dataset.c_str(),
                   mesh_->repaired_orientations);
    }
  }
  const TetMesh& mesh = *mesh_;
  unit_length_ = settings_.render.unit_length > 0 ? settings_.render.unit_length : default_unit_length(mesh);
  table_length_ = typical_stretch_length(mesh);
  std::vector<double> weights;
  if (settings_.balance == MeshBalance::Work) {
    weights = sweep_work_weights(mesh, balance_views(mesh, job), settings_.render.slices);
  }
  partitions_.clear();
  ScenePartition p;
  for (int n : leaves) {
    partitions_.push_back(partition_mesh(mesh, n, weights));
    const MeshPartition& mp = partitions_.back();
    p.dims = mp.dims, p.spacing = mp.spacing, p.centre = mp.centre;
    p.trees.push_back(mp.tree);
    p.data_key = topology_key(mesh).hash;
    if (options.memory_cap_bytes > 0) {
      for (int l = 0; l < n; ++l) {
        const std::uint64_t need = leaf_bytes(mp.tree, l);
        if (need > options.memory_cap_bytes) {
          throw InputError("sub-mesh " + std::to_string(l) + " of " + std::to_string(n) + " needs about " +
                           std::to_string(need >> 20) +
                           " MiB, over --memory-cap: use more rendering ranks or raise it");
        }
      }
    }
  }
  return p;
}

bool MeshScene::load_step(const FrameJob& job, const TransferFunction& tf, const ScenePartition& p,
                          const std::vector<int>& leaves, const PipelineOptions& options) {
  auto next = std::make_shared<const TetMesh>(read_mesh(job, settings_));
  if (topology_key(*next).hash != p.data_key) return false;
  mesh_ = std::move(next);
  // The same cells and points cut the same way: a reader that has not cut this
  // mesh yet cuts it now (the partition depends on nothing else).
  if (partitions_.empty()) partition(job, tf, leaves, options);
  scalars_only_ = true;  // each renderer holds this sub-mesh already: its scalars are enough
  return true;
}

std::vector<std::uint8_t> MeshScene::leaf_payload(const ScenePartition&, int cluster, int leaf) const {
  PVR_CHECK(mesh_ || pieces_, "mesh scene: a leaf asked for before the mesh was read");
  const MeshPartition& mp = partitions_[std::size_t(cluster)];
  ByteWriter w;
  if (scalars_only_) {
    const TetMesh sub = extract_sub_mesh(*mesh_, mp.leaf_tets[std::size_t(leaf)]);
    w.put<std::uint8_t>(2).put<std::int32_t>(leaf).put<std::uint64_t>(sub.scalars.size());
    w.put_bytes(sub.scalars.data(), sub.scalars.size() * sizeof(double));
    return std::move(w.bytes());
  }
  w.put<std::uint8_t>(pieces_ ? 1 : 0);
  w.put<std::int32_t>(leaf).put(mp.centre).put(unit_length_).put(table_length_);
  w.put<std::uint32_t>(std::uint32_t(mp.regions.nodes.size())).put<std::int32_t>(mp.regions.leaves);
  for (const RegionTree::Node& n : mp.regions.nodes) w.put(n);
  if (pieces_) {
    // Read in place: the pieces reaching the leaf's box, and the rule that picks its tetrahedra.
    const auto& [lo, hi] = mp.leaf_boxes[std::size_t(leaf)];
    std::vector<std::int32_t> wanted;
    for (std::size_t i = 0; i < piece_boxes_.size(); ++i) {
      const auto& [plo, phi] = piece_boxes_[i];
      if (glm::all(glm::lessThanEqual(plo, hi)) && glm::all(glm::lessThanEqual(lo, phi)))
        wanted.push_back(std::int32_t(i));
    }
    w.put_string(pieces_->path).put_string(pieces_->array).put(lo).put(hi);
    w.put<std::uint32_t>(std::uint32_t(mp.locator.nodes.size()));
    for (const MeshLeafLocator::Node& n : mp.locator.nodes) w.put(n);
    w.put<std::uint32_t>(std::uint32_t(wanted.size()));
    for (std::int32_t i : wanted) w.put(i);
    return std::move(w.bytes());
  }
  const TetMesh sub = extract_sub_mesh(*mesh_, mp.leaf_tets[std::size_t(leaf)]);
  w.put_string(sub.description);
  w.put<std::uint64_t>(sub.positions.size()).put<std::uint64_t>(sub.tets.size());
  w.put_bytes(sub.positions.data(), sub.positions.size() * sizeof(glm::dvec3));
  w.put_bytes(sub.scalars.data(), sub.scalars.size() * sizeof(double));
  w.put_bytes(sub.tets.data(), sub.tets.size() * sizeof(sub.tets[0]));
  return std::move(w.bytes());
}

void MeshScene::release_data() {
  mesh_.reset();
  if (!series_) partitions_.clear();  // a series' next steps are cut the same way
}

std::unique_ptr<LeafRenderer> MeshScene::make_leaf(const std::vector<std::uint8_t>& payload, const TransferFunction& tf,
                                                   const LeafRenderer* previous) const {
  ByteReader r(payload);
  const auto kind = r.get<std::uint8_t>();
  if (kind == 2) {  // a series' step of the same mesh: the previous step's sub-mesh, these scalars
    const auto* before = dynamic_cast<const MeshLeaf*>(previous);
    const int leaf = r.get<std::int32_t>();
    const auto count = r.get<std::uint64_t>();
    if (!before || before->leaf() != leaf) throw Error("a sub-mesh's scalars for a rank without its sub-mesh");
    if (count != before->vertices() || r.remaining() != count * sizeof(double))
      throw Error("sub-mesh scalars of the wrong size");
    std::vector<double> scalars(count);
    r.get_bytes(scalars.data(), count * sizeof(double));
    return before->with_scalars(std::move(scalars));
  }
  if (kind > 2) throw Error("sub-mesh message of an unknown kind");
  const bool in_place = kind != 0;
  const int leaf = r.get<std::int32_t>();
  const auto centre = r.get<glm::dvec3>();
  MeshRenderSettings settings = settings_.render;
  settings.unit_length = r.get<double>();
  const double table_length = r.get<double>();
  RegionTree regions;
  const auto region_nodes = r.get<std::uint32_t>();
  if (region_nodes > r.remaining() / sizeof(RegionTree::Node)) throw Error("sub-mesh message is cut short");
  regions.nodes.resize(region_nodes);
  regions.leaves = r.get<std::int32_t>();
  for (RegionTree::Node& n : regions.nodes) n = r.get<RegionTree::Node>();
  if (in_place) {
    const std::string path = r.get_string(), array = r.get_string();
    const auto box_lo = r.get<glm::dvec3>(), box_hi = r.get<glm::dvec3>();
    MeshLeafLocator locator;
    const auto nodes = r.get<std::uint32_t>();
    if (nodes > r.remaining() / sizeof(MeshLeafLocator::Node)) throw Error("sub-mesh message is cut short");
    locator.nodes.resize(nodes);
    for (MeshLeafLocator::Node& n : locator.nodes) n = r.get<MeshLeafLocator::Node>();
    const auto count = r.get<std::uint32_t>();
    if (count > r.remaining() / sizeof(std::int32_t)) throw Error("sub-mesh message is cut short");
    std::vector<int> wanted(count);
    for (int& i : wanted) i = r.get<std::int32_t>();
    const VtkMeshIndex index = read_vtk_mesh_index(path, array);
    for (int i : wanted) {
      if (i < 0 || std::size_t(i) >= index.files.size())
        throw InputError(path + ": the index changed while the job ran");
    }
    PieceReads reads;
    TetMesh sub = read_vtk_mesh_pieces(
        index, wanted, [&](const std::array<glm::dvec3, 4>& corners) { return locator.leaf_of_tet(corners) == leaf; },
        &reads);
    return std::make_unique<MeshLeaf>(std::move(sub), leaf, std::move(regions), centre, tf, settings, table_length,
                                      InPlaceReads{std::move(reads), {box_lo, box_hi}});
  }
  TetMesh sub;
  sub.description = r.get_string();
  const auto vertices = r.get<std::uint64_t>(), tets = r.get<std::uint64_t>();
  if (vertices > r.remaining() / (sizeof(glm::dvec3) + sizeof(double)) || tets > r.remaining() / sizeof(sub.tets[0])) {
    throw Error("sub-mesh message is cut short");
  }
  sub.positions.resize(vertices);
  sub.scalars.resize(vertices);
  sub.tets.resize(tets);
  r.get_bytes(sub.positions.data(), vertices * sizeof(glm::dvec3));
  r.get_bytes(sub.scalars.data(), vertices * sizeof(double));
  r.get_bytes(sub.tets.data(), tets * sizeof(sub.tets[0]));
  if (r.remaining() != 0) throw Error("sub-mesh message has the wrong size");
  finish_tet_mesh(sub, sub.description + " (sub-mesh " + std::to_string(leaf) + ")");
  return std::make_unique<MeshLeaf>(std::move(sub), leaf, std::move(regions), centre, tf, settings, table_length);
}

std::uint64_t MeshScene::leaf_bytes(const BspTree& tree, int leaf) const {
  const BspNode& n = tree.nodes[std::size_t(tree.leaves[std::size_t(leaf)])];
  return predicted_mesh_bytes(n.full, n.vertices);
}

MeshLeaf::MeshLeaf(TetMesh sub_mesh, int leaf, RegionTree regions, glm::dvec3 centre, const TransferFunction& tf,
                   const MeshRenderSettings& settings, double table_length, InPlaceReads reads)
    : mesh_(std::move(sub_mesh)),
      reads_(std::move(reads)),
      leaf_(leaf),
      regions_(std::move(regions)),
      centre_(centre),
      tf_(tf),
      settings_(settings),
      table_length_(table_length),
      integrate_(tf_, settings.unit_length, settings.integration, table_length) {
  if (settings_.slices == SliceUpdate::LockStep && !mesh_.tets.empty()) box_tree_ = std::make_unique<TetBoxTree>(mesh_);
}

std::unique_ptr<MeshLeaf> MeshLeaf::with_scalars(std::vector<double> scalars) const {
  TetMesh m = mesh_;
  m.scalars = std::move(scalars);
  m.scalar_min = m.scalars.empty() ? 0.0 : *std::min_element(m.scalars.begin(), m.scalars.end());
  m.scalar_max = m.scalars.empty() ? 0.0 : *std::max_element(m.scalars.begin(), m.scalars.end());
  for (double v : m.scalars)
    if (!std::isfinite(v)) throw InputError(m.description + ": a scalar of a step is not finite");
  return std::make_unique<MeshLeaf>(std::move(m), leaf_, regions_, centre_, tf_, settings_, table_length_, reads_);
}

PixelRect MeshLeaf::footprint(const Camera& camera) const { return {0, 0, camera.width(), camera.height()}; }

Image MeshLeaf::render(const Camera& camera, PixelRect rect, LeafFrameStats& stats) const {
  // The sub-mesh alone (all regions of it), for callers outside the fragment exchange.
  MeshFrameStats s;
  const Image full = render_mesh_sweep(mesh_, tf_, MeshCamera(centre_, camera), settings_, &s, {}, box_tree_.get());
  stats = {s.wall_seconds, s.cpu_seconds, s.intervals, 0, s.pixels_covered, 0};
  Image out(rect.width(), rect.height());
  for (int y = rect.y0; y < rect.y1; ++y)
    for (int x = rect.x0; x < rect.x1; ++x) out.at(x - rect.x0, y - rect.y0) = full.at(x, y);
  return out;
}

std::uint64_t MeshLeaf::acceleration_bytes() const { return box_tree_ ? box_tree_->bytes() : 0; }

nlohmann::json MeshLeaf::describe() const {
  nlohmann::json d = {{"tetrahedra", mesh_.tets.size()},
                      {"vertices", mesh_.positions.size()},
                      {"external_faces", mesh_.external_faces},
                      {"components", mesh_.components},
                      {"bytes_per_tet", mesh_.bytes_per_tet()}};
  if (!reads_.pieces.files.empty()) {
    const auto& [lo, hi] = reads_.box;
    d["pieces_read"] = reads_.pieces.files, d["bytes_read"] = reads_.pieces.bytes;
    d["box"] = {{lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z}};
  }
  return d;
}

std::vector<std::vector<std::uint8_t>> MeshLeaf::render_fragments(const Camera& camera, PixelRect band, PixelRect rows,
                                                                  FragmentRouting routing,
                                                                  LeafFrameStats& stats) const {
  const MeshCamera mesh_camera(centre_, camera);
  const bool by_region = routing == FragmentRouting::ByRegion;
  std::vector<StencilBand> bands;
  std::vector<int> row_owner(std::size_t(rows.height()), 0);  // by scanline: the leaf owning each of the rows
  for (int l = 0; l < regions_.leaves; ++l) {
    const PixelRect to_leaf = fragment_rows(band, rows, routing, l, regions_.leaves);
    bands.emplace_back(to_leaf);
    for (int y = to_leaf.y0; !by_region && y < to_leaf.y1; ++y) row_owner[std::size_t(y - rows.y0)] = l;
  }
  MeshFrameStats s;
  const StencilRouting to{by_region ? &regions_ : nullptr, &row_owner, rows.y0};
  sweep_mesh_stretches(
      mesh_, mesh_camera, settings_, rows.y0, rows.y1,
      [&](int) { return std::make_unique<StencilSink>(to, mesh_camera, integrate_, settings_.ert, bands); }, &s,
      box_tree_.get());
  std::vector<std::vector<std::uint8_t>> parts;
  std::uint64_t stencils = 0;
  for (const StencilBand& b : bands) {
    stencils += b.count();
    parts.push_back(encode_stencils(b));
  }
  stats = {s.wall_seconds, s.cpu_seconds, s.intervals, stencils, s.pixels_covered, 0};
  // The bounding rectangle of its stencils: the RGBA sub-image a volume leaf would send instead.
  std::vector<const StencilBand*> all;
  for (const StencilBand& b : bands) all.push_back(&b);
  const PixelRect covered = stencil_bounds(all);
  stats.footprint_pixels = std::uint64_t(covered.width()) * std::uint64_t(covered.height());
  return parts;
}

SubImage MeshLeaf::merge_fragments(const std::vector<std::vector<std::uint8_t>>& parts, PixelRect rows,
                                   LeafFrameStats& stats) const {
  std::vector<StencilBand> decoded;
  decoded.reserve(parts.size());
  std::uint64_t stencils = 0;
  for (std::size_t l = 0; l < parts.size(); ++l) {
    decoded.push_back(decode_stencils(parts[l], rows, int(l)));
    stencils += decoded.back().count();
  }
  std::vector<const StencilBand*> pointers;
  for (const StencilBand& b : decoded) pointers.push_back(&b);
  SubImage out;
  out.pixels = composite_stencils(pointers, settings_.ert, out.rect);
  stats.fragments = stencils;
  return out;
}

}  // namespace pvr
