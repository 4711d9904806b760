// Tetrahedral meshes: the readers (.tet, TetGen, legacy VTK ASCII and binary),
// the topology recovered on load, and bad input.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <sstream>

#include "pvr/irregular/mesh_readers.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

// A unit cube as 5 tetrahedra (the middle one and four corners), scalar = x + 2y + 3z.
const char* kCubeTet =
    "TET\n# a cube in five tetrahedra\n8 5\n"
    "0 0 0 0\n1 0 0 1\n0 1 0 2\n1 1 0 3\n0 0 1 3\n1 0 1 4\n0 1 1 5\n1 1 1 6\n"
    "0 1 2 4\n1 3 2 7\n1 4 5 7\n2 4 7 6\n1 2 4 7\n";

void expect_consistent_topology(const TetMesh& m) {
  ASSERT_EQ(m.neighbours.size(), m.tets.size());
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int k = 0; k < 4; ++k) {
      const std::int32_t n = m.neighbours[t][std::size_t(k)];
      if (n < 0) continue;
      int back = 0;
      for (std::int32_t b : m.neighbours[std::size_t(n)]) back += b == std::int32_t(t);
      EXPECT_EQ(back, 1) << "tetrahedra " << t << " and " << n;
    }
}

TEST(TetMesh, ReadsTheSharedVtkMesh) {
  const TetMesh m = read_tet_mesh(test::shared_data("tets/tetraMesh.vtk"));
  EXPECT_EQ(m.positions.size(), 55u);
  EXPECT_EQ(m.tets.size(), 160u);
  EXPECT_DOUBLE_EQ(m.scalar_min, 0.0);
  EXPECT_DOUBLE_EQ(m.scalar_max, 4.0);
  EXPECT_GT(m.external_faces, 0u);
  EXPECT_GE(m.components, 1u);
  EXPECT_GT(m.bytes_per_tet(), 16.0);
  EXPECT_LT(m.bytes_per_tet(), 200.0);
  expect_consistent_topology(m);
}

TEST(TetMesh, TopologyOfACube) {
  test::TempDir dir;
  const TetMesh m = read_tet_mesh(dir.write("cube.tet", kCubeTet));
  EXPECT_EQ(m.tets.size(), 5u);
  EXPECT_EQ(m.external_faces, 12u);  // six squares, two triangles each
  EXPECT_EQ(m.components, 1u);
  EXPECT_EQ(m.repaired_orientations, 0u);
  for (std::uint8_t e : m.vertex_external) EXPECT_EQ(e, 1);
  int inner = 0;
  for (std::int32_t n : m.neighbours[4]) inner += n >= 0;
  EXPECT_EQ(inner, 4);  // the middle tetrahedron touches the four corners
  expect_consistent_topology(m);
}

TEST(TetMesh, DisjointPiecesAreComponentsAndInvertedTetsAreRepaired) {
  test::TempDir dir;
  // Two separate tetrahedra, the second listed inverted.
  const TetMesh m = read_tet_mesh(dir.write(
      "two.tet", "TET\n8 2\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n5 0 0 1\n6 0 0 1\n5 1 0 1\n5 0 1 1\n0 1 2 3\n4 5 7 6\n"));
  EXPECT_EQ(m.components, 2u);
  EXPECT_EQ(m.repaired_orientations, 1u);
  EXPECT_EQ(m.external_faces, 8u);
}

TEST(TetMesh, TetgenFilesReadByEitherName) {
  test::TempDir dir;
  std::ostringstream node, ele;
  node << "8 3 1 0\n";
  const double p[8][4] = {{0, 0, 0, 0}, {1, 0, 0, 1}, {0, 1, 0, 2}, {1, 1, 0, 3}, {0, 0, 1, 3}, {1, 0, 1, 4}, {0, 1, 1, 5}, {1, 1, 1, 6}};
  for (int i = 0; i < 8; ++i) node << i + 1 << " " << p[i][0] << " " << p[i][1] << " " << p[i][2] << " " << p[i][3] << "\n";
  ele << "5 4 0\n1 1 2 3 5\n2 2 4 3 8\n3 2 5 6 8\n4 3 5 8 7\n5 2 3 5 8\n";
  dir.write("cube.node", node.str());
  const std::string ele_path = dir.write("cube.ele", ele.str());
  const TetMesh a = read_tet_mesh(ele_path), b = read_tet_mesh(dir.file("cube.node"));
  EXPECT_EQ(a.tets.size(), 5u);
  EXPECT_EQ(a.external_faces, 12u);
  EXPECT_EQ(b.tets, a.tets);
  EXPECT_DOUBLE_EQ(a.scalar_max, 6.0);
}

std::string big_endian_float(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  if constexpr (std::endian::native == std::endian::little) u = __builtin_bswap32(u);
  return std::string(reinterpret_cast<const char*>(&u), 4);
}

std::string big_endian_int(std::int32_t i) {
  std::uint32_t u = std::uint32_t(i);
  if constexpr (std::endian::native == std::endian::little) u = __builtin_bswap32(u);
  return std::string(reinterpret_cast<const char*>(&u), 4);
}

TEST(TetMesh, VtkBinaryEqualsAscii) {
  test::TempDir dir;
  const float p[5][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  const int cells[2][4] = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  std::string ascii = "# vtk DataFile Version 3.0\nsmall\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 5 float\n";
  std::string binary = "# vtk DataFile Version 3.0\nsmall\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 5 float\n";
  for (const auto& q : p) {
    ascii += std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + "\n";
    for (float v : q) binary += big_endian_float(v);
  }
  ascii += "CELLS 2 10\n";
  binary += "\nCELLS 2 10\n";
  for (const auto& c : cells) {
    ascii += "4 " + std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]) + " " + std::to_string(c[3]) + "\n";
    binary += big_endian_int(4);
    for (int v : c) binary += big_endian_int(v);
  }
  ascii += "CELL_TYPES 2\n10\n10\nPOINT_DATA 5\nSCALARS s float 1\nLOOKUP_TABLE default\n0 1 2 3 4\n";
  binary += "\nCELL_TYPES 2\n" + big_endian_int(10) + big_endian_int(10) + "\nPOINT_DATA 5\nSCALARS s float\nLOOKUP_TABLE default\n";
  for (int i = 0; i < 5; ++i) binary += big_endian_float(float(i));
  binary += "\n";
  const TetMesh a = read_tet_mesh(dir.write("a.vtk", ascii)), b = read_tet_mesh(dir.write("b.vtk", binary));
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_EQ(a.scalars, b.scalars);
  EXPECT_EQ(a.tets.size(), 2u);
  EXPECT_EQ(a.external_faces, 6u);
  // Truncated binary data names the offset.
  test::expect_input_error([&] { read_tet_mesh(dir.write("c.vtk", binary.substr(0, 120))); }, {"c.vtk", "truncated"});
}

TEST(TetMesh, BadInputGetsClearErrors) {
  test::TempDir dir;
  test::expect_input_error([&] { read_tet_mesh(dir.write("z.tet", "TET\n4 1\n0 0 0 0\n1 0 0 0\n0 1 0 0\n1 1 0 0\n0 1 2 3\n")); },
                           {"z.tet", "tetrahedron 0", "zero volume"});
  test::expect_input_error([&] { read_tet_mesh(dir.write("i.tet", "TET\n4 1\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 1 2 9\n")); },
                           {"i.tet", "line 7", "index 3 of tetrahedron 0"});
  test::expect_input_error([&] { read_tet_mesh(dir.write("n.tet", "TET\n4 1\n0 0 0 0\n1 0 0 nan\n0 1 0 0\n0 0 1 0\n0 1 2 3\n")); },
                           {"n.tet", "line 4", "finite"});
  test::expect_input_error([&] { read_tet_mesh(dir.write("t.tet", "TET\n4 1\n0 0 0 0\n1 0 0 0\n")); }, {"t.tet", "ends"});
  // Three tetrahedra on one face: not a manifold.
  test::expect_input_error(
      [&] {
        read_tet_mesh(dir.write("m.tet", "TET\n6 3\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 -1 0\n1 1 1 0\n"
                                         "0 1 2 3\n0 2 1 4\n0 1 2 5\n"));
      },
      {"m.tet", "more than two"});
  std::string hex = "# vtk DataFile Version 2.0\nh\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n";
  for (int i = 0; i < 8; ++i) hex += std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string(i >> 2) + "\n";
  hex += "CELLS 1 9\n8 0 1 3 2 4 5 7 6\nCELL_TYPES 1\n12\nPOINT_DATA 8\nSCALARS s float\nLOOKUP_TABLE default\n0 0 0 0 0 0 0 0\n";
  test::expect_input_error([&] { read_tet_mesh(dir.write("h.vtk", hex)); }, {"h.vtk", "type 12", "only tetrahedra"});
  test::expect_input_error([&] { read_tet_mesh(dir.write("x.msh", "")); }, {"x.msh", "unknown mesh format"});
}

}  // namespace
}  // namespace pvr

namespace pvr {
namespace {

TEST(Plot3d, BluntFinAndCombustor) {
  std::size_t dropped = 0;
  const TetMesh fin = read_plot3d(test::shared_data("plot3d/bluntfinxyz.bin"), test::shared_data("plot3d/bluntfinq.bin"),
                                  "density", &dropped);
  EXPECT_EQ(fin.positions.size(), 40960u);
  EXPECT_EQ(fin.tets.size() + dropped, 187395u);  // 39 x 31 x 31 cells, five each
  EXPECT_LT(dropped, 200u);                        // collapsed cells along the fin's singular line
  EXPECT_EQ(fin.components, 1u);
  EXPECT_GT(fin.scalar_min, 0.0);
  for (const char* field : {"pressure", "velocity", "x-momentum", "energy"}) {
    const TetMesh m = read_plot3d(test::shared_data("plot3d/bluntfinxyz.bin"), test::shared_data("plot3d/bluntfinq.bin"), field);
    EXPECT_EQ(m.tets.size(), fin.tets.size()) << field;
    EXPECT_LT(m.scalar_min, m.scalar_max) << field;
  }
  const TetMesh comb = read_plot3d(test::shared_data("plot3d/combxyz.bin"), test::shared_data("plot3d/combq.bin"), "density", &dropped);
  EXPECT_EQ(comb.tets.size() + dropped, 56u * 32u * 24u * 5u);
  EXPECT_EQ(comb.components, 1u);
}

std::string be32(std::uint32_t u) {
  if constexpr (std::endian::native == std::endian::little) u = __builtin_bswap32(u);
  return std::string(reinterpret_cast<const char*>(&u), 4);
}
std::string be_float(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  return be32(u);
}

TEST(Plot3d, IblankAndBadInput) {
  test::TempDir dir;
  // A 3x2x2 grid: two cells; point (2,0,0) blanked leaves one.
  std::string xyz = be32(3) + be32(2) + be32(2), q = be32(3) + be32(2) + be32(2);
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i) xyz += be_float(float(a == 0 ? i : a == 1 ? j : k));
  std::string iblank;
  for (int p = 0; p < 12; ++p) iblank += be32(p == 2 ? 0 : 1);
  q += be_float(0.5f) + be_float(0) + be_float(1e6f) + be_float(0);
  for (int a = 0; a < 5; ++a)
    for (int p = 0; p < 12; ++p) q += be_float(a == 0 ? 1.0f : a == 4 ? 3.0f : 0.1f);
  const std::string q_path = dir.write("g.q", q + std::string(16, '\0'));  // trailing bytes are fine
  EXPECT_EQ(read_plot3d(dir.write("g.xyz", xyz), q_path, "density").tets.size(), 10u);
  EXPECT_EQ(read_plot3d(dir.write("b.xyz", xyz + iblank), q_path, "pressure").tets.size(), 5u);
  test::expect_input_error([&] { read_plot3d(dir.file("g.xyz"), q_path, "vorticity"); }, {"vorticity", "density"});
  test::expect_input_error([&] { read_plot3d(dir.write("t.xyz", xyz.substr(0, 60)), q_path, "density"); }, {"t.xyz", "truncated"});
  test::expect_input_error([&] { read_plot3d(dir.write("l.xyz", be32(3) + be32(2) + be32(1 << 30)), q_path, "density"); },
                           {"l.xyz", "out of range"});
  test::expect_input_error(
      [&] { read_plot3d(dir.file("g.xyz"), test::shared_data("plot3d/combq.bin"), "density"); }, {"combq.bin", "the Q grid is 57x33x25"});
}

}  // namespace
}  // namespace pvr
