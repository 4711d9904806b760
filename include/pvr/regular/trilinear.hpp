#pragma once
// Trilinear interpolation of a volume at a point in voxel-index coordinates,
// and its gradient by central differences. Points are clamped to [0, n-1].
#include <algorithm>

#include "pvr/core/volume.hpp"

namespace pvr {

// Samples a block of voxels (stored as Voxel: the volume's type, which the
// caller checks) at *global* voxel-index coordinates: the block's
// voxel 0 is global voxel `offset`. Subtracting an integer offset from a float
// coordinate is exact, so a block samples bit-identically to the whole volume.
template <class Real, class Voxel = float>
struct VolumeSampler {
  const Voxel* values;
  int nx, ny, nz;
  std::size_t sy, sz;        // strides of y and z in the block
  Real ox, oy, oz;           // block offset
  Real max_x, max_y, max_z;  // the whole volume's last index (clamping is global)

  VolumeSampler(const Volume& block, glm::ivec3 offset, glm::ivec3 global_dims)
      : values(typed_voxels<Voxel>(block)),
        nx(block.dims.x),
        ny(block.dims.y),
        nz(block.dims.z),
        sy(std::size_t(block.dims.x)),
        sz(std::size_t(block.dims.x) * block.dims.y),
        ox(Real(offset.x)),
        oy(Real(offset.y)),
        oz(Real(offset.z)),
        max_x(Real(global_dims.x - 1)),
        max_y(Real(global_dims.y - 1)),
        max_z(Real(global_dims.z - 1)) {}

  explicit VolumeSampler(const Volume& v) : VolumeSampler(v, glm::ivec3(0), v.dims) {}

  // Any point: clamped to the whole volume first.
  Real sample(Real x, Real y, Real z) const {
    return sample_inside(std::clamp(x, Real(0), max_x), std::clamp(y, Real(0), max_y), std::clamp(z, Real(0), max_z));
  }

  // A point known to lie in the block up to rounding (ray samples inside the
  // clipped region): a stray -1e-6 truncates to cell 0 and extrapolates negligibly.
  Real sample_inside(Real x, Real y, Real z) const {
    x -= ox;
    y -= oy;
    z -= oz;
    const int ix = std::min(int(x), nx - 2), iy = std::min(int(y), ny - 2), iz = std::min(int(z), nz - 2);
    const Real fx = x - Real(ix), fy = y - Real(iy), fz = z - Real(iz);
    const Voxel* p = values + std::size_t(iz) * sz + std::size_t(iy) * sy + std::size_t(ix);
    const auto v = [p](std::size_t i) { return Real(p[i]); };
    const Real c00 = v(0) + (v(1) - v(0)) * fx;
    const Real c10 = v(sy) + (v(sy + 1) - v(sy)) * fx;
    const Real c01 = v(sz) + (v(sz + 1) - v(sz)) * fx;
    const Real c11 = v(sz + sy) + (v(sz + sy + 1) - v(sz + sy)) * fx;
    const Real c0 = c00 + (c10 - c00) * fy;
    const Real c1 = c01 + (c11 - c01) * fy;
    return c0 + (c1 - c0) * fz;
  }

  // Central differences one voxel apart, in index space (divide by spacing for physical units).
  void gradient(Real x, Real y, Real z, Real g[3]) const {
    g[0] = (sample(x + 1, y, z) - sample(x - 1, y, z)) * Real(0.5);
    g[1] = (sample(x, y + 1, z) - sample(x, y - 1, z)) * Real(0.5);
    g[2] = (sample(x, y, z + 1) - sample(x, y, z - 1)) * Real(0.5);
  }

  // 3x3x3 Sobel operator on the interpolated field, one voxel apart (26 samples).
  void sobel_gradient(Real x, Real y, Real z, Real g[3]) const {
    constexpr Real w[3] = {1, 2, 1};
    Real f[3][3][3];
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i)
          f[k][j][i] = (i == 1 && j == 1 && k == 1) ? Real(0) : sample(x + (i - 1), y + (j - 1), z + (k - 1));
    g[0] = g[1] = g[2] = 0;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        const Real wab = w[a] * w[b];
        g[0] += wab * (f[a][b][2] - f[a][b][0]);
        g[1] += wab * (f[a][2][b] - f[a][0][b]);
        g[2] += wab * (f[2][a][b] - f[0][a][b]);
      }
    }
    for (int a = 0; a < 3; ++a) g[a] *= Real(1.0 / 32.0);  // weights sum to 16, central span 2
  }
};

}  // namespace pvr
