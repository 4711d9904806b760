// Sub-meshes and stencils without MPI (issue 13): the mesh partition, the
// regions along a ray, the stencil sink's cuts and merges, and the whole
// exchange done in one process (every leaf's fragments merged per region and
// composited in the BSP order, or per scanline block for Ma's scheme) against
// the single-process sweep, on meshes with cells on the cut planes, vertices
// on pixel centres, empty sub-meshes and regions the view does not see.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "grid_meshes.hpp"
#include "pvr/core/view_order.hpp"
#include "pvr/io/image_io.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "pvr/irregular/parallel/mesh_partition.hpp"
#include "pvr/irregular/parallel/stencils.hpp"
#include "pvr/irregular/sweep/sweep_caster.hpp"
#include "pvr/pipeline/cluster_layout.hpp"
#include "pvr/pipeline/compositing_strategy.hpp"
#include "pvr/scenes/mesh_scene.hpp"
#include "test_support.hpp"
#include "tetgen_meshes.hpp"

namespace pvr {
namespace {

using test::grid_mesh;
using test::ramp_tf;

// What the pipeline's ranks do, in one process: partition, payloads, leaves,
// fragments exchanged, merged and composited. Returns the frame.
Image render_through_stencils(const std::shared_ptr<const TetMesh>& mesh, const TransferFunction& tf,
                              const CameraSpec& spec, int width, int height, int leaves, MeshBalance balance,
                              FragmentRouting routing, double ert = 0.995,
                              std::vector<std::size_t>* tets_per_leaf = nullptr) {
  MeshSceneSettings settings;
  settings.balance = balance;
  settings.render.threads = 2;
  settings.render.ert = ert;
  MeshScene scene(settings, mesh);
  FrameJob job;
  job.width = width, job.height = height;
  job.camera = spec;
  const ScenePartition p = scene.partition(job, tf, {leaves}, PipelineOptions{});
  std::vector<std::unique_ptr<LeafRenderer>> leaf;
  for (int l = 0; l < leaves; ++l) {
    leaf.push_back(scene.make_leaf(scene.leaf_payload(p, 0, l), tf));
    if (tets_per_leaf) tets_per_leaf->push_back(leaf.back()->describe()["tetrahedra"].get<std::size_t>());
  }
  // The camera as PipelineContext::make_camera builds it.
  CameraSpec centred = spec;
  if (centred.look_at) centred.look_at->eye -= p.centre, centred.look_at->center -= p.centre;
  const Camera camera(centred, 0.5 * glm::length(glm::dvec3(p.dims - 1) * p.spacing), width, height);
  const PixelRect band{0, 0, width, height};
  // The band in three pieces of rows, as the pipeline sends it: each piece's
  // fragments exchanged and merged on its own, the pieces' images joined.
  constexpr int kPieces = 3;
  std::vector<SubImage> merged(static_cast<std::size_t>(leaves));
  for (int piece = 0; piece < kPieces; ++piece) {
    const PixelRect rows{0, band_row_begin(piece, kPieces, height), width, band_row_begin(piece + 1, kPieces, height)};
    std::vector<std::vector<std::vector<std::uint8_t>>> sent(static_cast<std::size_t>(leaves));  // [from][to]
    for (int l = 0; l < leaves; ++l) {
      LeafFrameStats stats;
      sent[std::size_t(l)] = leaf[std::size_t(l)]->render_fragments(camera, band, rows, routing, stats);
    }
    for (int r = 0; r < leaves; ++r) {
      std::vector<std::vector<std::uint8_t>> received;
      for (int l = 0; l < leaves; ++l) received.push_back(sent[std::size_t(l)][std::size_t(r)]);
      LeafFrameStats stats;
      const SubImage part =
          leaf[std::size_t(r)]->merge_fragments(received, fragment_rows(band, rows, routing, r, leaves), stats);
      merged[std::size_t(r)] = composite_over(merged[std::size_t(r)], part);
    }
  }
  Image frame(width, height);
  if (routing == FragmentRouting::ByScanline) {
    for (const SubImage& s : merged) paste(s, frame);
    return frame;
  }
  SubImage acc;
  for (int l : leaves_front_to_back(p.trees[0], camera, p.spacing)) acc = composite_over(acc, merged[std::size_t(l)]);
  paste(acc, frame);
  return frame;
}

void expect_close(const Image& a, const Image& b, const std::string& what) {
  const ImageDifference d = compare_rgb8(a, b);
  EXPECT_LE(d.rms, 1.0 / 255) << what;
  EXPECT_LE(d.max_abs, 4.0 / 255 + 1e-9) << what;
}

// Every way of cutting and routing, both projections, against the sweep of the whole mesh.
void expect_matches_sweep(const std::shared_ptr<const TetMesh>& mesh, const CameraSpec& spec, int width, int height,
                          const std::string& what) {
  const TransferFunction tf = ramp_tf(mesh->scalar_min, mesh->scalar_max);
  MeshRenderSettings settings;
  settings.threads = 2;
  const Image whole = render_mesh_sweep(*mesh, tf, MeshCamera(*mesh, spec, width, height), settings);
  for (int leaves : {1, 2, 3, 5, 8}) {
    for (MeshBalance balance : {MeshBalance::Vertices, MeshBalance::Work}) {
      for (FragmentRouting routing : {FragmentRouting::ByRegion, FragmentRouting::ByScanline}) {
        const std::string label = what + ", " + std::to_string(leaves) + " leaves, " + kMeshBalanceNames.name(balance) +
                                  (routing == FragmentRouting::ByRegion ? ", by region" : ", by scanline");
        expect_close(render_through_stencils(mesh, tf, spec, width, height, leaves, balance, routing), whole, label);
      }
    }
  }
}

// Scattered vertices (no two share a coordinate) and tetrahedra over them: the
// partition needs only positions and indices.
TetMesh scattered_mesh(std::size_t vertices, std::size_t tets) {
  TetMesh m;
  std::uint64_t state = 12345;
  const auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) / double(1ull << 53);
  };
  for (std::size_t v = 0; v < vertices; ++v) m.positions.push_back({4 * next(), 2 * next(), next()});
  m.scalars.assign(vertices, 0.0);
  for (std::size_t t = 0; t < tets; ++t) {
    std::array<std::uint32_t, 4> tet;
    for (auto& i : tet) i = std::uint32_t(next() * double(vertices)) % std::uint32_t(vertices);
    m.tets.push_back(tet);
  }
  m.lo = m.hi = m.positions[0];
  for (const auto& p : m.positions) m.lo = glm::min(m.lo, p), m.hi = glm::max(m.hi, p);
  return m;
}

int region_of(const MeshPartition& p, const glm::dvec3& v) {
  int n = 0;
  while (p.regions.nodes[std::size_t(n)].axis >= 0) {
    const auto& node = p.regions.nodes[std::size_t(n)];
    n = node.children[v[node.axis] - p.centre[node.axis] >= node.plane ? 1 : 0];
  }
  return p.regions.nodes[std::size_t(n)].leaf;
}

TEST(MeshPartition, EveryTetrahedronOnceVerticesBalancedAnyLeafCount) {
  const TetMesh mesh = scattered_mesh(6000, 20000);
  for (int leaves = 1; leaves <= 12; ++leaves) {
    const MeshPartition p = partition_mesh(mesh, leaves);
    ASSERT_EQ(int(p.tree.leaves.size()), leaves);
    std::vector<int> seen(mesh.tets.size(), 0);
    std::size_t tets = 0;
    for (const auto& list : p.leaf_tets)
      for (std::uint32_t t : list) ++seen[t], ++tets;
    EXPECT_EQ(tets, mesh.tets.size());
    for (int s : seen) ASSERT_EQ(s, 1);
    EXPECT_EQ(p.tree.nodes[0].full, mesh.tets.size());
    // Vertices per region in proportion to its leaves: V / leaves within the cut grid's rounding.
    std::vector<std::size_t> in_box(std::size_t(leaves), 0);
    for (const glm::dvec3& v : mesh.positions) ++in_box[std::size_t(region_of(p, v))];
    const double mean = double(mesh.positions.size()) / leaves;
    for (std::size_t c : in_box) EXPECT_NEAR(double(c), mean, 0.01 * mean + 2) << leaves << " leaves";
    // Work weights (per tetrahedron, at its centroid) shift the cuts towards where the work is.
    std::vector<double> weights(mesh.tets.size(), 1.0);
    std::vector<glm::dvec3> centroid(mesh.tets.size());
    for (std::size_t t = 0; t < weights.size(); ++t) {
      for (std::uint32_t v : mesh.tets[t]) centroid[t] += 0.25 * mesh.positions[v];
      if (centroid[t].x < 1.5) weights[t] = 3.0;
    }
    const MeshPartition w = partition_mesh(mesh, leaves, weights);
    std::vector<double> weight_in(std::size_t(leaves), 0.0);
    double total = 0;
    for (std::size_t t = 0; t < weights.size(); ++t)
      weight_in[std::size_t(region_of(w, centroid[t]))] += weights[t], total += weights[t];
    for (double c : weight_in)
      EXPECT_NEAR(c, total / leaves, 0.01 * total / leaves + 6) << leaves << " leaves, weighted";
  }
  EXPECT_THROW(partition_mesh(mesh, 0), InputError);
}

TEST(MeshPartition, VerticesOnACutGoUpAndTiesGoToTheLowestLeaf) {
  // Vertices two at x = -1, three at x = 0, two at x = 1 (the partition reads positions and indices only).
  TetMesh m;
  m.positions = {{-1, 0, 0}, {-1, 1, 1}, {0, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}, {1, 1, 1}};
  m.scalars.assign(m.positions.size(), 0.0);
  m.tets = {{0, 2, 3, 4}, {0, 1, 2, 3}, {5, 2, 3, 4}, {6, 2, 3, 4}};
  m.lo = {-1, 0, 0}, m.hi = {1, 1, 1};
  const MeshPartition p = partition_mesh(m, 2);
  ASSERT_EQ(p.tree.nodes[0].axis, 0);
  // The cut lies between the 3rd and 4th of 7 vertices in x: on the plane x = 0, whose vertices go up.
  const double plane = p.regions.nodes[0].plane + p.centre.x;
  EXPECT_NEAR(plane, 0.0, 1e-5);
  // {0,2,3,4}: one vertex below, three above -> upper; {0,1,2,3}: 2 : 2, a tie -> the lower leaf.
  const auto& lower = p.leaf_tets[0];
  EXPECT_EQ(lower, std::vector<std::uint32_t>{1});
  EXPECT_EQ(p.leaf_tets[1].size(), 3u);
}

TEST(MeshPartition, SubMeshesHoldJustTheirVertices) {
  test::TempDir dir;
  const TetMesh mesh = test::two_spheres(dir);
  const MeshPartition p = partition_mesh(mesh, 4);
  std::size_t tets = 0;
  for (int l = 0; l < 4; ++l) {
    TetMesh sub = extract_sub_mesh(mesh, p.leaf_tets[std::size_t(l)]);
    std::set<std::uint32_t> used;
    for (std::uint32_t t : p.leaf_tets[std::size_t(l)])
      for (std::uint32_t v : mesh.tets[t]) used.insert(v);
    EXPECT_EQ(sub.positions.size(), used.size());
    const BspNode& leaf = p.tree.nodes[std::size_t(p.tree.leaves[std::size_t(l)])];
    EXPECT_EQ(leaf.vertices, used.size());
    EXPECT_EQ(leaf.full, sub.tets.size());
    finish_tet_mesh(sub, "sub-mesh");
    EXPECT_LE(sub.bytes(), predicted_mesh_bytes(leaf.full, leaf.vertices));
    tets += sub.tets.size();
  }
  EXPECT_EQ(tets, mesh.tets.size());
}

TEST(RegionTree, SpansFollowThePlanesAlongTheRay) {
  test::TempDir dir;
  const TetMesh mesh = test::cube_with_cavity(dir);
  const MeshPartition p = partition_mesh(mesh, 6);
  for (const bool perspective : {false, true}) {
    CameraSpec spec;
    spec.rotation_axis = {1, 2, 3};
    spec.rotation_degrees = 37;
    if (perspective) spec.projection = Projection::Perspective, spec.fov_degrees = 40;
    const MeshCamera camera(mesh, spec, 48, 40);
    std::vector<RegionTree::Span> spans;
    for (int y = 0; y < 40; y += 3)
      for (int x = 0; x < 48; x += 3) {
        p.regions.along_ray(camera, MeshCamera::sample_x(x), MeshCamera::sample_y(y), spans);
        ASSERT_FALSE(spans.empty());
        EXPECT_TRUE(std::isinf(spans.back().w_end));
        std::set<int> leaves;
        for (std::size_t i = 0; i < spans.size(); ++i) {
          EXPECT_TRUE(leaves.insert(spans[i].leaf).second) << "a convex region is crossed once";
          if (i > 0) {
            EXPECT_LT(spans[i - 1].w_end, spans[i].w_end);
          }
        }
        // The midpoint of each finite span lies in its region.
        const Ray ray = camera.camera().ray(MeshCamera::sample_x(x), MeshCamera::sample_y(y));
        for (std::size_t i = 1; i + 1 < spans.size(); ++i) {
          const double w = 0.5 * (spans[i - 1].w_end + spans[i].w_end);
          const double z = perspective ? -1.0 / w : w;
          const double t = (z - glm::dot(ray.origin - camera.camera().eye(), camera.camera().forward())) /
                           glm::dot(ray.direction, camera.camera().forward());
          const glm::dvec3 q = ray.origin + t * ray.direction;
          int n = 0;
          while (p.regions.nodes[std::size_t(n)].axis >= 0) {
            const auto& node = p.regions.nodes[std::size_t(n)];
            n = node.children[q[node.axis] >= node.plane ? 1 : 0];
          }
          EXPECT_EQ(p.regions.nodes[std::size_t(n)].leaf, spans[i].leaf);
        }
      }
  }
}

// The sink on one ray by hand: a stretch across a plane is cut in two whose
// composite is the whole; a stretch ending exactly on the plane is not cut
// (no empty stencil); contiguous stretches merge, a gap starts a new stencil.
TEST(StencilSink, CutsAtPlanesMergesNeighboursAndKeepsGaps) {
  TetMesh box;
  box.lo = {-1, -1, -1}, box.hi = {1, 1, 1};
  CameraSpec spec;  // looking down -Z: w is the camera depth along the ray
  const MeshCamera camera(box, spec, 8, 8);
  RegionTree regions;
  regions.leaves = 2;
  regions.nodes.resize(3);
  regions.nodes[0].axis = 2, regions.nodes[0].plane = 0.0, regions.nodes[0].children[0] = 1,
  regions.nodes[0].children[1] = 2;
  regions.nodes[1].leaf = 0, regions.nodes[2].leaf = 1;
  std::vector<RegionTree::Span> spans;
  regions.along_ray(camera, MeshCamera::sample_x(3), MeshCamera::sample_y(3), spans);
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_EQ(spans[0].leaf, 1);  // the eye is on +Z: the upper side first
  const double w_plane = spans[0].w_end;

  const TransferFunction tf({{0, {1, 0.5, 0.2}, 0.3}, {1, {0.2, 0.5, 1}, 0.6}});
  const SegmentIntegrator integrate(tf, 0.1, SegmentIntegration::Exact, 0.1);
  std::vector<StencilBand> bands(2, StencilBand({0, 0, 8, 8}));
  StencilSink sink({&regions, nullptr, 0}, camera, integrate, 1.0, bands);
  sink.begin_ray(3, 3, 1.0);
  sink.stretch(w_plane - 0.5, 0.0, w_plane - 0.2, 0.3, 0.3);  // in region 1
  sink.stretch(w_plane - 0.2, 0.3, w_plane, 0.5, 0.2);        // contiguous, ends on the plane
  sink.stretch(w_plane, 0.5, w_plane + 0.4, 0.9, 0.4);        // starts on it: region 0, whole
  sink.stretch(w_plane + 0.6, 0.9, w_plane + 0.8, 1.0, 0.2);  // after a gap
  sink.end_ray();
  ASSERT_EQ(bands[1].rows[3].size(), 1u);
  EXPECT_FLOAT_EQ(bands[1].rows[3][0].w0, float(w_plane - 0.5));
  EXPECT_FLOAT_EQ(bands[1].rows[3][0].w1, float(w_plane));
  ASSERT_EQ(bands[0].rows[3].size(), 2u);
  EXPECT_FLOAT_EQ(bands[0].rows[3][0].w0, float(w_plane));

  // One stretch across the plane = its two pieces composited.
  std::vector<StencilBand> cut(2, StencilBand({0, 0, 8, 8}));
  StencilSink across({&regions, nullptr, 0}, camera, integrate, 1.0, cut);
  across.begin_ray(3, 3, 1.0);
  across.stretch(w_plane - 0.5, 0.0, w_plane + 0.5, 1.0, 1.0);
  across.end_ray();
  ASSERT_EQ(cut[0].rows[3].size(), 1u);
  ASSERT_EQ(cut[1].rows[3].size(), 1u);
  Rgba both;
  composite_over(both, Rgba{cut[1].rows[3][0].colour.r, cut[1].rows[3][0].colour.g, cut[1].rows[3][0].colour.b,
                            cut[1].rows[3][0].colour.a});
  composite_over(both, Rgba{cut[0].rows[3][0].colour.r, cut[0].rows[3][0].colour.g, cut[0].rows[3][0].colour.b,
                            cut[0].rows[3][0].colour.a});
  const Rgba whole = integrate(0.0, 1.0, 1.0);
  EXPECT_NEAR(both.a, whole.a, 1e-6);
  EXPECT_NEAR(both.r, whole.r, 1e-6);
  EXPECT_NEAR(both.b, whole.b, 1e-6);
}

TEST(StencilExchange, MatchesTheSweepOnTetGenMeshes) {
  test::TempDir dir;
  CameraSpec oblique;
  oblique.rotation_axis = {1, 2, 3};
  oblique.rotation_degrees = 30;
  CameraSpec persp = oblique;
  persp.projection = Projection::Perspective;
  persp.fov_degrees = 40;
  for (const auto& [name, mesh] :
       {std::pair{"torus", test::torus(dir)}, std::pair{"cavity", test::cube_with_cavity(dir)},
        std::pair{"spheres", test::two_spheres(dir)}, std::pair{"graded 1:100,000", test::graded_cube(dir)}}) {
    const auto shared = std::make_shared<const TetMesh>(mesh);
    expect_matches_sweep(shared, oblique, 48, 40, std::string(name) + ", orthographic");
    expect_matches_sweep(shared, persp, 48, 40, std::string(name) + ", perspective");
  }
}

// A grid whose planes hold the cuts (vertex planes at dyadic coordinates on
// the cut grid), seen along its axes with vertices exactly on pixel centres
// (as in SweepDegenerate): faces lie in the BSP planes and stretches end
// exactly on them; the rays of the side view run inside planes.
TEST(StencilExchange, CellsOnCutPlanesAndVerticesOnPixelCentres) {
  test::TempDir dir;
  const auto mesh = std::make_shared<const TetMesh>(grid_mesh(
      dir, {-8, -4.5, -1.5, 0.5, 2.5, 5.5, 8}, {-16, -11.5, -6.5, -2.5, 0.5, 3.5, 9.5, 16}, {-16, -8, 0, 8, 16}));
  const MeshPartition p = partition_mesh(*mesh, 4);
  int planes_on_vertices = 0;
  for (const auto& n : p.regions.nodes) {
    if (n.axis < 0) continue;
    for (const glm::dvec3& v : mesh->positions) {
      if (v[n.axis] - p.centre[n.axis] == n.plane) {
        ++planes_on_vertices;
        break;
      }
    }
  }
  EXPECT_GT(planes_on_vertices, 0) << "some cut plane holds grid vertices";
  CameraSpec front;
  front.zoom = 0.75;
  ASSERT_EQ(MeshCamera(*mesh, front, 64, 64).screen({0.5, 3.5, 0.5}).x, 32.5);
  expect_matches_sweep(mesh, front, 64, 64, "front, vertices on pixel centres");
  CameraSpec side = front;
  side.rotation_degrees = 90;
  expect_matches_sweep(mesh, side, 64, 64, "side, rays in the grid planes");
  CameraSpec persp = front;
  persp.projection = Projection::Perspective;
  persp.fov_degrees = 50;
  expect_matches_sweep(mesh, persp, 64, 64, "perspective");
}

// Without early termination the exchange is the sweep's image to rounding.
TEST(StencilExchange, WithoutEarlyTerminationEqualsTheSweep) {
  test::TempDir dir;
  const auto mesh = std::make_shared<const TetMesh>(test::torus(dir));
  const TransferFunction tf = ramp_tf(mesh->scalar_min, mesh->scalar_max);
  CameraSpec spec;
  spec.rotation_axis = {1, 1, 0};
  spec.rotation_degrees = 50;
  MeshRenderSettings settings;
  settings.ert = 1.0;
  const Image whole = render_mesh_sweep(*mesh, tf, MeshCamera(*mesh, spec, 64, 48), settings);
  for (FragmentRouting routing : {FragmentRouting::ByRegion, FragmentRouting::ByScanline}) {
    const Image parts = render_through_stencils(mesh, tf, spec, 64, 48, 7, MeshBalance::Vertices, routing, 1.0);
    const ImageDifference d = compare_float(parts, whole);
    EXPECT_LE(d.max_abs, 1e-5);
  }
}

// Empty sub-meshes (one tetrahedron, five leaves) and regions out of view (zoomed in).
TEST(StencilExchange, EmptySubMeshesAndRegionsOutOfView) {
  TetMesh one;
  one.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  one.scalars = {0, 0.3, 0.6, 1};
  one.tets = {{0, 1, 2, 3}};
  finish_tet_mesh(one, "one tetrahedron");
  const auto single = std::make_shared<const TetMesh>(one);
  const TransferFunction tf = ramp_tf(0, 1);
  CameraSpec spec;
  spec.rotation_axis = {1, 1, 0};
  spec.rotation_degrees = 25;
  std::vector<std::size_t> tets;
  const Image parts = render_through_stencils(single, tf, spec, 32, 32, 5, MeshBalance::Vertices,
                                              FragmentRouting::ByRegion, 0.995, &tets);
  EXPECT_EQ(std::count(tets.begin(), tets.end(), 0u), 4);
  expect_close(parts, render_mesh_sweep(one, tf, MeshCamera(one, spec, 32, 32), MeshRenderSettings{}),
               "one tetrahedron, 5 leaves");

  test::TempDir dir;
  const auto spheres = std::make_shared<const TetMesh>(test::two_spheres(dir));
  CameraSpec zoomed;
  zoomed.zoom = 4;
  zoomed.look_at = LookAt{{1.0, 0.35, 5}, {1.0, 0.35, -0.2}, {0, 1, 0}};
  expect_matches_sweep(spheres, zoomed, 40, 40, "zoomed onto one sphere");
}

}  // namespace
}  // namespace pvr
