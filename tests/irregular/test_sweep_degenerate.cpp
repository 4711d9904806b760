// The sweep on degenerate and extreme input (issue 5): vertices exactly on
// scanlines and pixel centres, grids whose planes hold many vertices and
// contain the rays, duplicate vertices, a sliver, coordinates offset by 1e6, a
// mesh outside the view or around the eye, an empty mesh. Nothing crashes,
// nothing is NaN, and where there is an image it matches the reference.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <vector>

#include "grid_meshes.hpp"
#include "pvr/core/error.hpp"
#include "pvr/io/image_io.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "pvr/irregular/sweep/naive_caster.hpp"
#include "pvr/irregular/sweep/sweep_caster.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

using test::grid_mesh;
using test::ramp_tf;

void expect_finite(const Image& image, const char* what) {
  for (const Pixel& p : image.pixels()) {
    ASSERT_TRUE(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b) && std::isfinite(p.a)) << what;
    ASSERT_TRUE(p.a >= 0.0f && p.a <= 1.0f + 1e-6f) << what;
  }
}

// Sweep and reference agree; returns the pixels the sweep covered.
std::uint64_t expect_matches_reference(const TetMesh& mesh, const CameraSpec& spec, int width, int height,
                                       const char* what) {
  const MeshCamera camera(mesh, spec, width, height);
  const TransferFunction tf = ramp_tf(mesh.scalar_min, mesh.scalar_max);
  MeshRenderSettings settings;
  MeshFrameStats sweep_stats, ref_stats;
  const Image sweep = render_mesh_sweep(mesh, tf, camera, settings, &sweep_stats);
  const Image reference = render_mesh_reference(mesh, tf, camera, settings, &ref_stats);
  expect_finite(sweep, what);
  const ImageDifference d = compare_rgb8(sweep, reference);
  EXPECT_LE(d.rms, 1.0 / 255) << what;
  EXPECT_LE(d.max_abs, 4.0 / 255 + 1e-9) << what;
  EXPECT_EQ(sweep_stats.pixels_covered, ref_stats.pixels_covered) << what;
  return sweep_stats.pixels_covered;
}

// Extents 16 x 32 x 32 (a half diagonal of 24) at zoom 0.75 in a 64x64 image:
// the front view maps world (x, y) to screen (x + 32, 32 - y) exactly, so the
// grid's half-integer lines put vertices exactly on pixel centres and
// scanlines, and its integer lines on pixel edges.
TEST(SweepDegenerate, VerticesOnScanlinesPixelCentresAndPlanesOfRays) {
  test::TempDir dir;
  const TetMesh mesh = grid_mesh(dir, {-8, -4.5, -1.5, 0.5, 2.5, 5.5, 8}, {-16, -11.5, -6.5, -2.5, 0.5, 3.5, 9.5, 16},
                                 {-16, -7.5, 0.5, 8.5, 16});
  CameraSpec front;
  front.zoom = 0.75;
  const MeshCamera camera(mesh, front, 64, 64);
  const ScreenVertex s = camera.screen({0.5, 3.5, 0.5});
  ASSERT_EQ(s.x, 32.5);  // a pixel centre
  ASSERT_EQ(s.y, 28.5);  // a scanline
  EXPECT_GT(expect_matches_reference(mesh, front, 64, 64, "front, vertices on pixel centres"), 400u);
  CameraSpec side = front;
  side.rotation_degrees = 90;
  expect_matches_reference(mesh, side, 64, 64, "side: grid planes hold the rays");
  CameraSpec top = front;
  top.rotation_axis = {1, 0, 0};
  top.rotation_degrees = 90;
  expect_matches_reference(mesh, top, 64, 64, "top");
  CameraSpec diagonal = front;
  diagonal.rotation_degrees = 45;
  expect_matches_reference(mesh, diagonal, 64, 64, "45 degrees");
  CameraSpec persp = front;
  persp.projection = Projection::Perspective;
  persp.fov_degrees = 50;
  expect_matches_reference(mesh, persp, 64, 64, "perspective front");
}

// Two unit-cube blocks side by side whose common face's vertices are
// duplicated (two components touching along a crack, their faces there cut
// along crossing diagonals): the same image as the block with shared vertices.
TEST(SweepDegenerate, DuplicateVertices) {
  const char* cube = "0 1 2 4\n1 3 2 7\n1 4 5 7\n2 4 7 6\n1 2 4 7\n";
  std::string text = "TET\n16 10\n";
  for (int block = 0; block < 2; ++block)
    for (int i = 0; i < 8; ++i) {
      const double x = block + (i & 1), y = (i >> 1) & 1, z = i >> 2;
      // grid_mesh's density, linear on these vertices (y is 0 or 1).
      const double density = 1.0 + 0.02 * x + 0.01 * y / 16 + 0.015 * z;
      text +=
          std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + " " + std::to_string(density) + "\n";
    }
  for (int block = 0; block < 2; ++block) {
    std::istringstream in(cube);
    int v;
    int k = 0;
    while (in >> v) text += std::to_string(v + 8 * block) + (++k % 4 ? " " : "\n");
  }
  test::TempDir dir;
  const TetMesh cracked = read_tet_mesh(dir.write("cracked.tet", text));
  EXPECT_EQ(cracked.components, 2u);
  CameraSpec oblique;
  oblique.rotation_axis = {0.3, 1, 0.2};
  oblique.rotation_degrees = 70;
  expect_matches_reference(cracked, oblique, 48, 48, "duplicate vertices");
  CameraSpec front;
  expect_matches_reference(cracked, front, 48, 48, "duplicate vertices, front");
  const TetMesh joined = grid_mesh(dir, {0, 1, 2}, {0, 1}, {0, 1});
  EXPECT_EQ(joined.components, 1u);
  const TransferFunction tf = ramp_tf(joined.scalar_min, joined.scalar_max);
  MeshRenderSettings settings;
  settings.unit_length = 0.05;  // both meshes alike (the default follows the bounding box, which is the same anyway)
  const Image a = render_mesh_sweep(cracked, tf, MeshCamera(cracked, oblique, 48, 48), settings);
  const Image b = render_mesh_sweep(joined, tf, MeshCamera(joined, oblique, 48, 48), settings);
  const ImageDifference d = compare_rgb8(a, b);
  EXPECT_LE(d.rms, 1.0 / 255);
  EXPECT_LE(d.max_abs, 4.0 / 255 + 1e-9);
}

// The front view, a quarter turn about x and an oblique view.
std::vector<CameraSpec> front_side_and_oblique() {
  CameraSpec side, oblique;
  side.rotation_axis = {1, 0, 0};
  side.rotation_degrees = 90;
  oblique.rotation_axis = {0.3, 1, 0.2};
  oblique.rotation_degrees = 70;
  return {CameraSpec{}, side, oblique};
}

// Meshes pinched at a vertex or an edge: the sweep walks around each vertex
// through shared faces, and must also find the other cube's fan there.
TEST(SweepDegenerate, PinchedAtACornerOrAnEdge) {
  test::TempDir dir;
  for (const auto& [name, offset] : {std::pair{"corner", std::array{1, 1, 1}}, {"edge", std::array{1, 1, 0}}}) {
    const TetMesh mesh =
        read_tet_mesh(dir.write(std::string(name) + ".tet", test::two_cubes(offset[0], offset[1], offset[2])));
    ASSERT_FALSE(mesh.pinched_fans.empty()) << name;
    for (const CameraSpec& spec : front_side_and_oblique()) {
      const std::uint64_t covered = expect_matches_reference(mesh, spec, 48, 48, name);
      EXPECT_GT(covered, 100u) << name;
    }
  }
}

// A vertex 1,200 tetrahedra meet at, seen from the side and obliquely: the
// sweep's walk around it switches from its linear search to a table.
TEST(SweepDegenerate, AVertexManyTetrahedraMeetAt) {
  test::TempDir dir;
  const TetMesh mesh = read_tet_mesh(dir.write("hub.tet", test::hub_tets(600)));
  for (const CameraSpec& spec : front_side_and_oblique())
    EXPECT_GT(expect_matches_reference(mesh, spec, 64, 64, "hub"), 500u);
}

// Four tetrahedra around a sliver of volume ~1e-12 of theirs.
TEST(SweepDegenerate, SliverTetrahedron) {
  std::string text = "TET\n6 5\n0 0 0 0\n1 0 0 1\n1 1 0 2\n0 1 1e-12 1\n0.5 0.5 1 3\n0.5 0.5 -1 -1\n";
  // The sliver 0 1 2 3; its faces 0 1 3 and 1 2 3 face up, 0 1 2 and 0 2 3 down
  // (vertex 3 is lifted), each capped by a tetrahedron to the apex on its side.
  text += "0 1 2 3\n0 1 3 4\n1 2 3 4\n0 1 2 5\n0 2 3 5\n";
  test::TempDir dir;
  const TetMesh m = read_tet_mesh(dir.write("sliver.tet", text));
  double smallest = INFINITY, total = 0;
  for (const auto& t : m.tets) {
    const glm::dvec3 a = m.positions[t[0]];
    const double v = glm::dot(m.positions[t[1]] - a, glm::cross(m.positions[t[2]] - a, m.positions[t[3]] - a)) / 6;
    smallest = std::min(smallest, v), total += v;
  }
  EXPECT_LT(smallest / (total / 5), 1e-11);
  for (double degrees : {0.0, 33.0, 90.0}) {
    CameraSpec spec;
    spec.rotation_axis = {1, 0.2, 0};
    spec.rotation_degrees = degrees;
    expect_matches_reference(m, spec, 40, 40, "sliver");
  }
}

TEST(SweepDegenerate, CoordinatesOffsetByAMillion) {
  TetMesh mesh = read_tet_mesh(test::shared_data("tets/tetraMesh.vtk"));
  TetMesh moved = mesh;
  for (auto& p : moved.positions) p += glm::dvec3(1e6, -2e6, 3e6);
  moved.lo += glm::dvec3(1e6, -2e6, 3e6), moved.hi += glm::dvec3(1e6, -2e6, 3e6);
  CameraSpec spec;
  spec.rotation_axis = {1, 1, 0};
  spec.rotation_degrees = 40;
  const TransferFunction tf = ramp_tf(mesh.scalar_min, mesh.scalar_max);
  MeshRenderSettings settings;
  const Image a = render_mesh_sweep(mesh, tf, MeshCamera(mesh, spec, 80, 64), settings);
  const Image b = render_mesh_sweep(moved, tf, MeshCamera(moved, spec, 80, 64), settings);
  expect_finite(b, "offset 1e6");
  const ImageDifference d = compare_rgb8(a, b);
  EXPECT_LE(d.rms, 1.0 / 255);
  EXPECT_LE(d.max_abs, 4.0 / 255 + 1e-9);
  expect_matches_reference(moved, spec, 80, 64, "offset 1e6");
  spec.projection = Projection::Perspective;
  expect_matches_reference(moved, spec, 80, 64, "offset 1e6, perspective");
}

TEST(SweepDegenerate, OutsideTheViewAndAroundTheEye) {
  const TetMesh mesh = read_tet_mesh(test::shared_data("tets/tetraMesh.vtk"));
  const TransferFunction tf = ramp_tf(mesh.scalar_min, mesh.scalar_max);
  const glm::dvec3 c = 0.5 * (mesh.lo + mesh.hi);
  const double size = glm::length(mesh.hi - mesh.lo);
  MeshRenderSettings settings;
  // Looking away from the mesh, orthographic (a view box beside it) and perspective (the mesh behind the eye).
  CameraSpec away;
  away.look_at = LookAt{c + glm::dvec3(0, 0, 3 * size), c + glm::dvec3(size, 0, 2.8 * size), {0, 1, 0}};
  away.zoom = 4;
  for (const Projection projection : {Projection::Orthographic, Projection::Perspective}) {
    away.projection = projection;
    MeshFrameStats stats;
    const Image image = render_mesh_sweep(mesh, tf, MeshCamera(mesh, away, 32, 32), settings, &stats);
    expect_finite(image, "away");
    EXPECT_EQ(stats.pixels_covered, 0u);
    for (const Pixel& p : image.pixels()) EXPECT_EQ(p.a, 0.0f);
  }
  CameraSpec behind;
  behind.projection = Projection::Perspective;
  behind.look_at = LookAt{c + glm::dvec3(0, 0, 2 * size), c + glm::dvec3(0, 0, 4 * size), {0, 1, 0}};
  MeshFrameStats stats;
  render_mesh_sweep(mesh, tf, MeshCamera(mesh, behind, 32, 32), settings, &stats);
  EXPECT_EQ(stats.pixels_covered, 0u);
  // The eye inside the mesh: refused with a clear message.
  CameraSpec inside;
  inside.projection = Projection::Perspective;
  inside.look_at = LookAt{c, c + glm::dvec3(0, 0, -1), {0, 1, 0}};
  test::expect_input_error([&] { render_mesh_sweep(mesh, tf, MeshCamera(mesh, inside, 32, 32), settings); },
                           {"eye plane"});
}

TEST(SweepDegenerate, EmptyMesh) {
  test::TempDir dir;
  const TetMesh empty = read_tet_mesh(dir.write("empty.tet", "TET\n0 0\n"));
  EXPECT_EQ(empty.tets.size(), 0u);
  for (const Projection projection : {Projection::Orthographic, Projection::Perspective}) {
    CameraSpec spec;
    spec.projection = projection;
    MeshFrameStats stats;
    const Image image = render_mesh_sweep(empty, ramp_tf(0, 1), MeshCamera(empty, spec, 16, 16), {}, &stats);
    EXPECT_EQ(stats.pixels_covered, 0u);
    for (const Pixel& p : image.pixels()) EXPECT_EQ(p.a, 0.0f);
    render_mesh_reference(empty, ramp_tf(0, 1), MeshCamera(empty, spec, 16, 16), {});
  }
}

}  // namespace
}  // namespace pvr
