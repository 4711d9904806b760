#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "pvr/io/tin_writer.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

HeightField small_dem() {
  HeightField d;
  d.allocate(3, 2, "small");
  for (std::size_t i = 0; i < 6; ++i) {
    d.heights[i] = double(i) * 1.5;
    d.valid[i] = 1;
  }
  d.x0 = 100;
  d.y0 = 50;
  d.dx = d.dy = 10;
  return d;
}

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_two(TinWriter& w) {
  w.add_triangle({0, 0}, {2, 0}, {2, 1});
  w.add_triangle({0, 0}, {2, 1}, {0, 1});
  w.close();
}

TEST(TinWriter, ObjPlyOff) {
  test::TempDir dir;
  const HeightField dem = small_dem();
  {
    TinWriter w(dir.file("t.obj"), dem);
    write_two(w);
    EXPECT_EQ(w.vertex_count(), 4u);
    EXPECT_EQ(w.triangle_count(), 2u);
    const std::string obj = slurp(dir.file("t.obj"));
    EXPECT_NE(obj.find("v 2 1 7.5\n"), std::string::npos) << obj;  // column 2, row 1: height index 5
    EXPECT_NE(obj.find("f 1 3 4\n"), std::string::npos) << obj;
  }
  {
    TinWriter w(dir.file("t.ply"), dem, /*georef=*/true);
    write_two(w);
    const std::string ply = slurp(dir.file("t.ply"));
    EXPECT_NE(ply.find("element vertex 4\n"), std::string::npos);
    EXPECT_NE(ply.find("element face 2\n"), std::string::npos);
    EXPECT_NE(ply.find("120 40 7.5\n"), std::string::npos) << ply;  // map coordinates
    EXPECT_FALSE(std::filesystem::exists(dir.file("t.ply.faces.tmp")));
  }
  {
    TinWriter w(dir.file("t.off"), dem);
    write_two(w);
    const std::string off = slurp(dir.file("t.off"));
    EXPECT_EQ(off.rfind("OFF\n4 2 0\n", 0), 0u) << off;
    EXPECT_NE(off.find("3 0 2 3\n"), std::string::npos) << off;
  }
  test::expect_input_error([&] { TinWriter(dir.file("t.stl"), dem); }, {"unknown TIN format '.stl'"});
}

// pvrsh writes a TIN streamed from pvrd, without the DEM: vertices by position
// and height, triangles by index, in any order of the vertices given. The file
// must be pvr tin's, byte for byte (vertices numbered in first use).
TEST(TinWriter, VerticesByPositionGiveTheSameFile) {
  test::TempDir dir;
  const HeightField dem = small_dem();
  for (const char* ext : {".obj", ".ply", ".off"}) {
    for (bool georef : {false, true}) {
      const std::string a = dir.file(std::string("a") + ext), b = dir.file(std::string("b") + ext);
      {
        TinWriter w(a, dem, georef);
        write_two(w);
      }
      TinWriter w(b, tin_grid_of(dem), georef);
      // Given in another order than they are used: (2,1) first, (0,1) last.
      const glm::ivec2 points[4] = {{2, 1}, {0, 0}, {2, 0}, {0, 1}};
      for (glm::ivec2 p : points) w.add_vertex(p, dem.at(p.x, p.y));
      w.add_indexed_triangle(1, 2, 0);
      w.add_indexed_triangle(1, 0, 3);
      test::expect_input_error([&] { w.add_indexed_triangle(0, 1, 4); }, {"uses vertex 4", "only 4 were given"});
      w.close();
      EXPECT_EQ(w.vertex_count(), 4u);
      EXPECT_EQ(slurp(a), slurp(b)) << ext << (georef ? " georef" : "");
    }
  }
}

}  // namespace
}  // namespace pvr
