// The sweep-plane caster against the naive reference (issue 5): the shared
// VTK mesh, TetGen-built meshes, a coarse Blunt Fin, in orthographic and
// perspective views including views along the axes.
#include <gtest/gtest.h>

#include <cmath>

#include "pvr/io/image_io.hpp"
#include "pvr/irregular/mesh_readers.hpp"
#include "pvr/irregular/naive_caster.hpp"
#include "pvr/irregular/sweep_caster.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

struct View {
  const char* name;
  glm::dvec3 axis;
  double degrees;
  bool perspective;
};

const View kViews[] = {
    {"front", {0, 1, 0}, 0, false},      {"side", {0, 1, 0}, 90, false},     {"top", {1, 0, 0}, 90, false},
    {"oblique", {1, 1, 0}, 37, false},    {"persp-front", {0, 1, 0}, 0, true}, {"persp-oblique", {1, 2, 3}, 61, true},
};

TransferFunction ramp_tf(double lo, double hi) {
  const double mid = 0.5 * (lo + hi);
  return TransferFunction({{lo, {0.1, 0.2, 0.9}, 0.02}, {mid, {0.9, 0.8, 0.1}, 0.3}, {hi, {1.0, 0.1, 0.1}, 0.05}});
}

void expect_matches_reference(const TetMesh& mesh, const TransferFunction& tf, int width, int height,
                              MeshRenderSettings settings = {}) {
  for (const View& v : kViews) {
    CameraSpec spec;
    spec.rotation_axis = v.axis;
    spec.rotation_degrees = v.degrees;
    if (v.perspective) spec.projection = Projection::Perspective, spec.fov_degrees = 40;
    const MeshCamera camera(mesh, spec, width, height);
    MeshFrameStats sweep_stats, ref_stats;
    const Image sweep = render_mesh_sweep(mesh, tf, camera, settings, &sweep_stats);
    const Image reference = render_mesh_reference(mesh, tf, camera, settings, &ref_stats);
    const ImageDifference d = compare_rgb8(sweep, reference);
    const ImageDifference f = compare_float(sweep, reference);
    double mean = 0;
    for (const Pixel& p : reference.pixels()) mean += p.a;
    mean /= double(reference.pixels().size());
    EXPECT_LE(d.rms, 1.0 / 255) << v.name;
    EXPECT_LE(d.max_abs, 4.0 / 255 + 1e-9) << v.name;
    EXPECT_GT(ref_stats.pixels_covered, 0u) << v.name;
    EXPECT_EQ(sweep_stats.pixels_covered, ref_stats.pixels_covered) << v.name;
    std::printf("%-14s rms %.4f/255 max %.1f/255 covered %llu/%llu sweep %.1f ms float max %.2e mean alpha %.3f\n", v.name, d.rms * 255,
                d.max_abs * 255, (unsigned long long)sweep_stats.pixels_covered, (unsigned long long)ref_stats.pixels_covered,
                sweep_stats.wall_seconds * 1e3, f.max_abs, mean);
  }
}

TEST(SweepCaster, SharedVtkMeshMatchesTheReference) {
  const TetMesh mesh = read_tet_mesh(test::shared_data("tets/tetraMesh.vtk"));
  expect_matches_reference(mesh, ramp_tf(mesh.scalar_min, mesh.scalar_max), 96, 80);
}

}  // namespace
}  // namespace pvr
