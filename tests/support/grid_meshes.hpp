#pragma once
// Rectilinear PLOT3D grids written by the tests and read back as tetrahedral
// meshes (5 per cell), and the transfer function the degenerate-case tests
// use over a mesh's scalar range; two cubes touching at a corner or an edge
// as a .tet text; a vertex hundreds of tetrahedra meet at.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "pvr/core/transfer_function.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "test_support.hpp"

namespace pvr::test {

inline std::string be32(std::uint32_t v) {
  std::string s(4, '\0');
  for (int i = 0; i < 4; ++i) s[std::size_t(i)] = char((v >> (24 - 8 * i)) & 0xff);
  return s;
}
inline std::string be_float(float f) { return be32(std::bit_cast<std::uint32_t>(f)); }

// A curvilinear (here rectilinear) PLOT3D grid on the given lines, density f(x, y, z).
inline TetMesh grid_mesh(const TempDir& dir, const std::vector<double>& xs, const std::vector<double>& ys,
                         const std::vector<double>& zs) {
  std::string xyz = be32(std::uint32_t(xs.size())) + be32(std::uint32_t(ys.size())) + be32(std::uint32_t(zs.size()));
  std::string q = xyz + be_float(0) + be_float(0) + be_float(0) + be_float(0);
  for (int axis = 0; axis < 3; ++axis)
    for (double z : zs)
      for (double y : ys)
        for (double x : xs) xyz += be_float(float(axis == 0 ? x : axis == 1 ? y : z));
  for (int a = 0; a < 5; ++a)
    for (double z : zs)
      for (double y : ys)
        for (double x : xs)
          q += be_float(a == 0 ? float(1.0 + 0.02 * x + 0.01 * y * y / 16 + 0.015 * z) : a == 4 ? 1.0f : 0.0f);
  return read_plot3d(dir.write("g.xyz", xyz), dir.write("g.q", q), "density");
}

// Two five-tetrahedron cubes, the second moved by `offset` (its corners that
// land on the first's are the same vertices): touching at a corner or an edge,
// they pinch the mesh there.
inline std::string two_cubes(int ox, int oy, int oz) {
  std::vector<std::array<int, 3>> positions;
  auto index = [&](std::array<int, 3> p) {
    for (std::size_t i = 0; i < positions.size(); ++i)
      if (positions[i] == p) return int(i);
    positions.push_back(p);
    return int(positions.size() - 1);
  };
  const int cube[5][4] = {{0, 1, 2, 4}, {1, 3, 2, 7}, {1, 4, 5, 7}, {2, 4, 7, 6}, {1, 2, 4, 7}};
  std::string tets;
  for (const std::array<int, 3> o : {std::array<int, 3>{0, 0, 0}, {ox, oy, oz}})
    for (const auto& tet : cube) {
      for (int k = 0; k < 4; ++k) {
        const int i = tet[k];
        tets += std::to_string(index({o[0] + (i & 1), o[1] + ((i >> 1) & 1), o[2] + (i >> 2)})) + (k < 3 ? " " : "\n");
      }
    }
  std::string text = "TET\n" + std::to_string(positions.size()) + " 10\n";
  for (const auto& p : positions)  // a linear scalar
    text += std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + " " +
            std::to_string(1.0 + 0.5 * p[0] + 0.25 * p[1] + 0.125 * p[2]) + "\n";
  return text + tets;
}

// A vertex 2 * ring tetrahedra meet at: a ring of points around the origin in
// z = 0 and an apex above and below, as a .tet text (scalar 1 at the hub, 2
// and 3 at the apexes, 4 on the ring).
inline std::string hub_tets(int ring) {
  std::string text =
      "TET\n" + std::to_string(ring + 3) + " " + std::to_string(2 * ring) + "\n0 0 0 1\n0 0 1 2\n0 0 -1 3\n";
  for (int i = 0; i < ring; ++i) {
    const double a = 2 * M_PI * i / ring;
    text += std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0 4\n";
  }
  for (int i = 0; i < ring; ++i) {
    const int r0 = 3 + i, r1 = 3 + (i + 1) % ring;
    text += "0 1 " + std::to_string(r0) + " " + std::to_string(r1) + "\n";
    text += "0 2 " + std::to_string(r1) + " " + std::to_string(r0) + "\n";
  }
  return text;
}

inline TransferFunction ramp_tf(double lo, double hi) {
  return TransferFunction(
      {{lo, {0.1, 0.2, 0.9}, 0.05}, {0.5 * (lo + hi), {0.9, 0.8, 0.1}, 0.4}, {hi, {1.0, 0.1, 0.1}, 0.1}});
}

}  // namespace pvr::test
