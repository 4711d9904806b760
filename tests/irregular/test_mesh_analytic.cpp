// Closed-form checks of the sweep (issue 5): a single tetrahedron and a cube
// of five tetrahedra, viewed along -z, with a constant scalar or the scalar
// z, render to the emission-absorption integral written out by hand:
//   constant s:            alpha = 1 - exp(-tau(s) L),            rgb = c(s) alpha
//   s = z, colour fixed:   alpha = 1 - exp(-(tau0 L + (tau1 - tau0) L^2 / 2))
//   s = z, tau fixed:      rgb = c_b alpha + (c_t - c_b) / L (L - alpha / tau)
// where L is the ray's length inside (1 - x - y for the tetrahedron, 1 for the
// cube), tau0/tau1 the extinction at s = 0/1, c_t the colour where the ray
// enters (z = L) and c_b where it leaves (z = 0).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "pvr/irregular/sweep/sweep_caster.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

enum class Scalar { Constant, Z };

TetMesh make_mesh(const test::TempDir& dir, bool cube, Scalar scalar) {
  std::string text;
  const auto vertex = [&](double x, double y, double z) {
    const double s = scalar == Scalar::Constant ? 0.5 : z;
    text += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + " " + std::to_string(s) + "\n";
  };
  if (cube) {
    text = "TET\n8 5\n";
    for (int i = 0; i < 8; ++i) vertex(i & 1, (i >> 1) & 1, i >> 2);
    text += "0 1 2 4\n1 3 2 7\n1 4 5 7\n2 4 7 6\n1 2 4 7\n";
  } else {
    text = "TET\n4 1\n";
    vertex(0, 0, 0), vertex(1, 0, 0), vertex(0, 1, 0), vertex(0, 0, 1);
    text += "0 1 2 3\n";
  }
  return read_tet_mesh(dir.write("m.tet", text));
}

struct Expected {
  double r, a;
};

void expect_closed_form(bool cube, Scalar scalar, const TransferFunction& tf,
                        const std::function<Expected(double length)>& formula) {
  test::TempDir dir;
  const TetMesh mesh = make_mesh(dir, cube, scalar);
  const MeshCamera camera(mesh, CameraSpec{}, 64, 64);  // the front view: rays along -z
  MeshRenderSettings settings;
  settings.unit_length = 1.0;
  settings.ert = 1.0;
  settings.threads = 1;
  MeshFrameStats stats;
  const Image image = render_mesh_sweep(mesh, tf, camera, settings, &stats);
  std::size_t checked = 0;
  double worst = 0;
  for (int row = 0; row < 64; ++row)
    for (int col = 0; col < 64; ++col) {
      const Ray ray = camera.camera().ray(MeshCamera::sample_x(col), MeshCamera::sample_y(row));
      const glm::dvec3 p = ray.origin + camera.centre();
      const double length = cube ? 1.0 : 1.0 - p.x - p.y;
      const bool inside = p.x > 0 && p.y > 0 && (cube ? p.x < 1 && p.y < 1 : length > 0);
      const Pixel got = image.at(col, row);
      if (!inside) {
        // Outside (or exactly on) the silhouette: nothing, up to a stretch of no length.
        EXPECT_LE(got.a, 1e-6) << col << "," << row;
        continue;
      }
      const Expected e = formula(length);
      EXPECT_NEAR(got.a, e.a, 2e-6) << col << "," << row << " length " << length;
      EXPECT_NEAR(got.r, e.r, 2e-6) << col << "," << row << " length " << length;
      worst = std::max({worst, std::abs(got.a - e.a), std::abs(got.r - e.r)});
      ++checked;
    }
  EXPECT_GT(checked, cube ? 400u : 200u);
  std::printf("%s, %s scalar: %zu pixels, worst difference %.2e\n", cube ? "cube" : "tetrahedron",
              scalar == Scalar::Constant ? "constant" : "linear", checked, worst);
}

double extinction(double opacity) { return std::log(1.0 / (1.0 - opacity)); }

TEST(MeshAnalytic, ConstantScalar) {
  // Colour red 0.2 -> 1, opacity 0.3 -> 0.9 over s in [0, 1]; s = 0.5.
  const TransferFunction tf({{0.0, {0.2, 0, 0}, 0.3}, {1.0, {1.0, 0, 0}, 0.9}});
  const double tau = 0.5 * (extinction(0.3) + extinction(0.9)), c = 0.6;
  for (bool cube : {false, true}) {
    expect_closed_form(cube, Scalar::Constant, tf, [&](double L) {
      const double a = -std::expm1(-tau * L);
      return Expected{c * a, a};
    });
  }
}

TEST(MeshAnalytic, LinearScalarLinearExtinction) {
  const TransferFunction tf({{0.0, {0.7, 0, 0}, 0.2}, {1.0, {0.7, 0, 0}, 0.95}});
  const double tau0 = extinction(0.2), tau1 = extinction(0.95);
  for (bool cube : {false, true}) {
    expect_closed_form(cube, Scalar::Z, tf, [&](double L) {
      const double a = -std::expm1(-(tau0 * L + (tau1 - tau0) * L * L / 2));
      return Expected{0.7 * a, a};
    });
  }
}

TEST(MeshAnalytic, LinearScalarLinearColour) {
  const TransferFunction tf({{0.0, {0.1, 0, 0}, 0.6}, {1.0, {0.9, 0, 0}, 0.6}});
  const double tau = extinction(0.6);
  for (bool cube : {false, true}) {
    expect_closed_form(cube, Scalar::Z, tf, [&](double L) {
      // The ray enters at z = L (scalar L: colour 0.1 + 0.8 L) and leaves at z = 0 (colour 0.1).
      const double a = -std::expm1(-tau * L), c_top = 0.1 + 0.8 * L, c_bottom = 0.1;
      return Expected{c_bottom * a + (c_top - c_bottom) / L * (L - a / tau), a};
    });
  }
}

}  // namespace
}  // namespace pvr
