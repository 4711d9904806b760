// Tetrahedral meshes: the readers (.tet, TetGen, legacy VTK ASCII and binary),
// the topology recovered on load, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

#include "grid_meshes.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "pvr/irregular/mesh/vertex_star.hpp"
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
  EXPECT_EQ(m.external_vertices.size(), 8u);
  EXPECT_TRUE(m.pinched_fans.empty());
  int inner = 0;
  for (std::int32_t n : m.neighbours[4]) inner += n >= 0;
  EXPECT_EQ(inner, 4);  // the middle tetrahedron touches the four corners
  expect_consistent_topology(m);
}

// The walk around each vertex finds exactly the tetrahedra that use it.
void expect_stars_complete(const TetMesh& m) {
  std::vector<std::vector<std::uint32_t>> incident(m.positions.size());
  for (std::uint32_t t = 0; t < m.tets.size(); ++t)
    for (std::uint32_t v : m.tets[t]) incident[v].push_back(t);
  VertexStar star;
  for (std::uint32_t v = 0; v < m.positions.size(); ++v) {
    if (incident[v].empty()) continue;
    for (std::uint32_t seed : {incident[v].front(), incident[v].back()}) {
      std::vector<std::uint32_t> walked = star.collect(m, v, seed);
      std::sort(walked.begin(), walked.end());
      EXPECT_EQ(walked, incident[v]) << "vertex " << v << " from tetrahedron " << seed;
    }
  }
}

TEST(TetMesh, WalksAroundVerticesIncludingPinchedOnes) {
  expect_stars_complete(read_tet_mesh(test::shared_data("tets/tetraMesh.vtk")));
  test::TempDir dir;
  const TetMesh corner = read_tet_mesh(dir.write("corner.tet", test::two_cubes(1, 1, 1)));
  EXPECT_EQ(corner.positions.size(), 15u);
  EXPECT_EQ(corner.components, 2u);
  EXPECT_EQ(corner.pinched_fans.size(), 2u);  // the shared corner's two fans
  expect_stars_complete(corner);
  const TetMesh edge = read_tet_mesh(dir.write("edge.tet", test::two_cubes(1, 1, 0)));
  EXPECT_EQ(edge.positions.size(), 14u);
  EXPECT_EQ(edge.pinched_fans.size(), 4u);  // both ends of the shared edge, two fans each
  EXPECT_TRUE(std::is_sorted(edge.pinched_fans.begin(), edge.pinched_fans.end()));
  expect_stars_complete(edge);
}

// A vertex 1,200 tetrahedra meet at (a ring of 600 points around it, an apex
// above and below): past the linear search's limit the walk keeps a table, and
// still finds each tetrahedron once.
TEST(TetMesh, WalksAroundAVertexManyTetrahedraMeetAt) {
  const int ring = 600;
  test::TempDir dir;
  const TetMesh m = read_tet_mesh(dir.write("hub.tet", test::hub_tets(ring)));
  EXPECT_EQ(m.components, 1u);
  EXPECT_TRUE(m.pinched_fans.empty());
  VertexStar star;
  EXPECT_EQ(star.collect(m, 0, 0).size(), std::size_t(2 * ring));
  EXPECT_EQ(star.collect(m, 1, 0).size(), std::size_t(ring));
  expect_stars_complete(m);
}

TEST(TetMesh, DisjointPiecesAreComponentsAndInvertedTetsAreRepaired) {
  test::TempDir dir;
  // Two separate tetrahedra, the second listed inverted.
  const TetMesh m = read_tet_mesh(dir.write(
      "two.tet",
      "TET\n8 2\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n5 0 0 1\n6 0 0 1\n5 1 0 1\n5 0 1 1\n0 1 2 3\n4 5 7 6\n"));
  EXPECT_EQ(m.components, 2u);
  EXPECT_EQ(m.repaired_orientations, 1u);
  EXPECT_EQ(m.external_faces, 8u);
}

TEST(TetMesh, TetgenFilesReadByEitherName) {
  test::TempDir dir;
  std::ostringstream node, ele;
  node << "8 3 1 0\n";
  const double p[8][4] = {{0, 0, 0, 0}, {1, 0, 0, 1}, {0, 1, 0, 2}, {1, 1, 0, 3},
                          {0, 0, 1, 3}, {1, 0, 1, 4}, {0, 1, 1, 5}, {1, 1, 1, 6}};
  for (int i = 0; i < 8; ++i)
    node << i + 1 << " " << p[i][0] << " " << p[i][1] << " " << p[i][2] << " " << p[i][3] << "\n";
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
    ascii += "4 " + std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]) + " " +
             std::to_string(c[3]) + "\n";
    binary += big_endian_int(4);
    for (int v : c) binary += big_endian_int(v);
  }
  ascii += "CELL_TYPES 2\n10\n10\nPOINT_DATA 5\nSCALARS s float 1\nLOOKUP_TABLE default\n0 1 2 3 4\n";
  binary += "\nCELL_TYPES 2\n" + big_endian_int(10) + big_endian_int(10) +
            "\nPOINT_DATA 5\nSCALARS s float\nLOOKUP_TABLE default\n";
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
  test::expect_input_error(
      [&] { read_tet_mesh(dir.write("z.tet", "TET\n4 1\n0 0 0 0\n1 0 0 0\n0 1 0 0\n1 1 0 0\n0 1 2 3\n")); },
      {"z.tet", "tetrahedron 0", "zero volume"});
  test::expect_input_error(
      [&] { read_tet_mesh(dir.write("i.tet", "TET\n4 1\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 1 2 9\n")); },
      {"i.tet", "line 7", "index 3 of tetrahedron 0"});
  test::expect_input_error(
      [&] { read_tet_mesh(dir.write("n.tet", "TET\n4 1\n0 0 0 0\n1 0 0 nan\n0 1 0 0\n0 0 1 0\n0 1 2 3\n")); },
      {"n.tet", "line 4", "finite"});
  test::expect_input_error([&] { read_tet_mesh(dir.write("t.tet", "TET\n4 1\n0 0 0 0\n1 0 0 0\n")); },
                           {"t.tet", "ends"});
  // Three tetrahedra on one face: not a manifold.
  test::expect_input_error(
      [&] {
        read_tet_mesh(dir.write("m.tet",
                                "TET\n6 3\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 -1 0\n1 1 1 0\n"
                                "0 1 2 3\n0 2 1 4\n0 1 2 5\n"));
      },
      {"m.tet", "more than two"});
  // Two tetrahedra on the same side of their shared face overlap.
  test::expect_input_error(
      [&] {
        read_tet_mesh(dir.write("o.tet", "TET\n5 2\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n1 1 1 0\n0 1 2 3\n0 1 2 4\n"));
      },
      {"o.tet", "tetrahedra 0 and 1 overlap", "same side of their shared face"});
  std::string hex = "# vtk DataFile Version 2.0\nh\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n";
  for (int i = 0; i < 8; ++i)
    hex += std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string(i >> 2) + "\n";
  hex +=
      "CELLS 1 9\n8 0 1 3 2 4 5 7 6\nCELL_TYPES 1\n12\nPOINT_DATA 8\nSCALARS s float\nLOOKUP_TABLE default\n0 0 0 0 0 "
      "0 0 0\n";
  std::string poly = hex;
  poly.replace(poly.find("CELL_TYPES 1\n12"), 15, "CELL_TYPES 1\n42");
  test::expect_input_error([&] { read_tet_mesh(dir.write("p.vtk", poly)); }, {"p.vtk", "type 42", "hexahedra (12)"});
  std::string short_hex = hex;
  short_hex.replace(short_hex.find("CELLS 1 9\n8 0 1 3 2 4 5 7 6"), 26, "CELLS 1 8\n7 0 1 3 2 4 5 7");
  test::expect_input_error([&] { read_tet_mesh(dir.write("s.vtk", short_hex)); },
                           {"s.vtk", "lists 7 points, expected 8"});
  test::expect_input_error([&] { read_tet_mesh(dir.write("x.msh", "")); }, {"x.msh", "unknown mesh format"});
}

double mesh_volume(const TetMesh& m) {
  double v = 0;
  for (const auto& t : m.tets) {
    const glm::dvec3 a = m.positions[t[0]];
    v += glm::dot(m.positions[t[1]] - a, glm::cross(m.positions[t[2]] - a, m.positions[t[3]] - a)) / 6.0;
  }
  return v;
}

// A 2x2x2 block of unit cells whose point numbers are shuffled (so the
// smallest-index diagonals point every way), as hexahedra, voxels and pairs of
// wedges. Shared faces must match: only the block's 6 x 4 boundary squares (48
// triangles) are external, and the volume is 8.
TEST(TetMesh, VtkHexahedraWedgesAndVoxelsSplitConsistently) {
  int number[27];
  for (int i = 0; i < 27; ++i) number[i] = (i * 11 + 5) % 27;  // a permutation: gcd(11, 27) = 1
  std::string points, cells, types, scalars;
  std::vector<glm::dvec3> where(27);
  for (int i = 0; i < 27; ++i) where[std::size_t(number[i])] = {i % 3, (i / 3) % 3, i / 9};
  for (const auto& p : where) {
    points += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
    scalars += std::to_string(p.x + p.y * p.z) + "\n";
  }
  const auto id = [&](int x, int y, int z) { return std::to_string(number[x + 3 * y + 9 * z]); };
  int cell_count = 0, list_size = 0;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) {
        const int kind = (x + 2 * y + 4 * z) % 3;
        const std::string c000 = id(x, y, z), c100 = id(x + 1, y, z), c010 = id(x, y + 1, z),
                          c110 = id(x + 1, y + 1, z), c001 = id(x, y, z + 1), c101 = id(x + 1, y, z + 1),
                          c011 = id(x, y + 1, z + 1), c111 = id(x + 1, y + 1, z + 1);
        if (kind == 0) {  // hexahedron
          cells += "8 " + c000 + " " + c100 + " " + c110 + " " + c010 + " " + c001 + " " + c101 + " " + c111 + " " +
                   c011 + "\n";
          types += "12\n";
          cell_count += 1, list_size += 9;
        } else if (kind == 1) {  // voxel
          cells += "8 " + c000 + " " + c100 + " " + c010 + " " + c110 + " " + c001 + " " + c101 + " " + c011 + " " +
                   c111 + "\n";
          types += "11\n";
          cell_count += 1, list_size += 9;
        } else {  // two wedges, cut along the vertical plane through 000-110
          cells += "6 " + c000 + " " + c100 + " " + c110 + " " + c001 + " " + c101 + " " + c111 + "\n";
          cells += "6 " + c000 + " " + c110 + " " + c010 + " " + c001 + " " + c111 + " " + c011 + "\n";
          types += "13\n13\n";
          cell_count += 2, list_size += 14;
        }
      }
  const std::string legacy = "# vtk DataFile Version 4.2\nblock\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 27 double\n" +
                             points + "CELLS " + std::to_string(cell_count) + " " + std::to_string(list_size) + "\n" +
                             cells + "CELL_TYPES " + std::to_string(cell_count) + "\n" + types +
                             "POINT_DATA 27\nSCALARS s double 1\nLOOKUP_TABLE default\n" + scalars;
  test::TempDir dir;
  const TetMesh m = read_tet_mesh(dir.write("block.vtk", legacy));
  EXPECT_NEAR(mesh_volume(m), 8.0, 1e-12);
  EXPECT_EQ(m.external_faces, 48u);
  EXPECT_EQ(m.components, 1u);
  EXPECT_EQ(m.repaired_orientations, 0u);
  expect_consistent_topology(m);

  // The same cells in VTK 5.1's OFFSETS/CONNECTIVITY arrays.
  std::string offsets = "0", connectivity;
  {
    std::istringstream in(cells);
    int n, at = 0;
    while (in >> n) {
      for (int i = 0; i < n; ++i) {
        std::string v;
        in >> v;
        connectivity += v + " ";
      }
      at += n;
      offsets.append(" ").append(std::to_string(at));
    }
  }
  const std::string v51 =
      "# vtk DataFile Version 5.1\nblock\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 27 double\n" + points + "CELLS " +
      std::to_string(cell_count + 1) + " " + std::to_string(list_size - cell_count) + "\nOFFSETS vtktypeint64\n" +
      offsets + "\nCONNECTIVITY vtktypeint64\n" + connectivity + "\nCELL_TYPES " + std::to_string(cell_count) + "\n" +
      types + "POINT_DATA 27\nSCALARS s double 1\nLOOKUP_TABLE default\n" + scalars;
  const TetMesh m51 = read_tet_mesh(dir.write("block51.vtk", v51));
  EXPECT_EQ(m51.tets, m.tets);
  std::string bad = v51;
  bad.replace(bad.find("OFFSETS vtktypeint64\n0"), 22, "OFFSETS vtktypeint64\n9");
  test::expect_input_error([&] { read_tet_mesh(dir.write("bad51.vtk", bad)); }, {"bad51.vtk", "OFFSETS: cell 0"});
}

// A unit cube as six pyramids on its faces, apex at the centre; a hexahedron
// collapsed into a wedge by repeated points drops its empty pieces.
TEST(TetMesh, VtkPyramidsAndCollapsedCells) {
  std::string points;
  for (int i = 0; i < 8; ++i)
    points += std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string(i >> 2) + "\n";
  points += "0.5 0.5 0.5\n";
  const char* faces[6] = {"0 1 3 2", "4 5 7 6", "0 1 5 4", "2 3 7 6", "0 2 6 4", "1 3 7 5"};
  std::string cells, types;
  for (const char* f : faces) {
    cells.append("5 ").append(f).append(" 8\n");
    types.append("14\n");
  }
  const std::string scalars = "0 1 2 3 4 5 6 7 8\n";
  const std::string text = "# vtk DataFile Version 3.0\np\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 9 float\n" +
                           points + "CELLS 6 36\n" + cells + "CELL_TYPES 6\n" + types +
                           "POINT_DATA 9\nSCALARS s float\nLOOKUP_TABLE default\n" + scalars;
  test::TempDir dir;
  const TetMesh m = read_tet_mesh(dir.write("pyr.vtk", text));
  EXPECT_EQ(m.tets.size(), 12u);
  EXPECT_NEAR(mesh_volume(m), 1.0, 1e-12);
  EXPECT_EQ(m.external_faces, 12u);
  // Hexahedron 0 1 3 2 | 4 5 5 4: the top face collapsed to an edge, a wedge.
  const std::string wedge =
      "# vtk DataFile Version 3.0\nw\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 9 float\n" + points +
      "CELLS 1 9\n8 0 1 3 2 4 5 5 4\nCELL_TYPES 1\n12\nPOINT_DATA 9\nSCALARS s float\nLOOKUP_TABLE default\n" + scalars;
  const TetMesh w = read_tet_mesh(dir.write("w.vtk", wedge));
  EXPECT_NEAR(mesh_volume(w), 0.5, 1e-12);
  EXPECT_GT(w.dropped_tets, 0u);
}

}  // namespace
}  // namespace pvr

namespace pvr {
namespace {

TEST(Plot3d, BluntFinAndCombustor) {
  std::size_t dropped = 0;
  const TetMesh fin = read_plot3d(test::shared_data("plot3d/bluntfinxyz.bin"),
                                  test::shared_data("plot3d/bluntfinq.bin"), "density", &dropped);
  EXPECT_EQ(fin.positions.size(), 40960u);
  EXPECT_EQ(fin.tets.size() + dropped, 187395u);  // 39 x 31 x 31 cells, five each
  EXPECT_LT(dropped, 200u);                       // collapsed cells along the fin's singular line
  EXPECT_EQ(fin.components, 1u);
  EXPECT_GT(fin.scalar_min, 0.0);
  for (const char* field : {"pressure", "velocity", "x-momentum", "energy"}) {
    const TetMesh m =
        read_plot3d(test::shared_data("plot3d/bluntfinxyz.bin"), test::shared_data("plot3d/bluntfinq.bin"), field);
    EXPECT_EQ(m.tets.size(), fin.tets.size()) << field;
    EXPECT_LT(m.scalar_min, m.scalar_max) << field;
  }
  const TetMesh comb =
      read_plot3d(test::shared_data("plot3d/combxyz.bin"), test::shared_data("plot3d/combq.bin"), "density", &dropped);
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
  test::expect_input_error([&] { read_plot3d(dir.write("t.xyz", xyz.substr(0, 60)), q_path, "density"); },
                           {"t.xyz", "truncated"});
  test::expect_input_error(
      [&] { read_plot3d(dir.write("l.xyz", be32(3) + be32(2) + be32(1 << 30)), q_path, "density"); },
      {"l.xyz", "out of range"});
  test::expect_input_error([&] { read_plot3d(dir.file("g.xyz"), test::shared_data("plot3d/combq.bin"), "density"); },
                           {"combq.bin", "the Q grid is 57x33x25"});
}

}  // namespace
}  // namespace pvr
