#pragma once
// Streams a TIN to OBJ, PLY (ASCII) or OFF as its triangles are made: memory
// holds only the map from grid points to vertex numbers, never the triangles.
// PLY and OFF put counts in their headers, so their vertices and faces go to
// two temporary files first, joined under the header by close().
// A vertex is "x y z": x the column, y the row counted from the DEM's first
// row, z the height; with georef, x and y are map coordinates instead.
//
// Two ways in, one file format: triangles of grid points whose heights come
// from the DEM (`pvr tin`), or vertices given by position and height and
// triangles by their indices (pvrsh writing a TIN streamed from pvrd, which
// has no DEM). Vertices are numbered in the order they are first used either
// way, so the same TIN gives the same file, byte for byte.
#include <cstdio>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "pvr/io/height_field.hpp"

namespace pvr {

// Where the grid lies on the map (HeightField's x0, y0, dx, dy) and what the
// file's comment names.
struct TinGrid {
  std::string description;
  double x0 = 0, y0 = 0, dx = 1, dy = 1;
};
TinGrid tin_grid_of(const HeightField& dem);

class TinWriter {
 public:
  TinWriter(const std::string& path, const HeightField& dem, bool georef = false);
  TinWriter(const std::string& path, TinGrid grid, bool georef = false);  // vertices by position
  ~TinWriter();
  TinWriter(const TinWriter&) = delete;
  TinWriter& operator=(const TinWriter&) = delete;

  // A triangle of grid points, counter-clockwise in (column, row); needs the DEM.
  void add_triangle(glm::ivec2 a, glm::ivec2 b, glm::ivec2 c);
  // By position: the next vertex (numbered from 0 in the order given), then triangles of
  // given vertices; each vertex is written when a triangle first uses it.
  // Throws InputError for an index not given yet.
  void add_vertex(glm::ivec2 grid_point, double height);
  void add_indexed_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);

  void close();  // completes the file; throws Error on an I/O failure

  std::size_t vertex_count() const { return ids_.empty() ? written_of_given_ : ids_.size(); }
  std::size_t triangle_count() const { return triangles_; }

 private:
  enum class Format { Obj, Ply, Off };
  void open();
  std::size_t vertex(glm::ivec2 p);
  void write_vertex(glm::ivec2 p, double height);
  void write_face(std::size_t i, std::size_t j, std::size_t k);

  const HeightField* dem_ = nullptr;
  TinGrid grid_;
  std::string path_;
  Format format_;
  bool georef_;
  std::FILE* main_ = nullptr;                           // OBJ: the file; PLY/OFF: vertices
  std::FILE* faces_ = nullptr;                          // PLY/OFF only
  std::unordered_map<std::uint64_t, std::size_t> ids_;  // grid point -> number (DEM input)
  struct GivenVertex {
    glm::ivec2 p;
    double height;
    std::size_t number;  // in the file, or kUnwritten
  };
  static constexpr std::size_t kUnwritten = ~std::size_t(0);
  std::vector<GivenVertex> given_;  // by-position input
  std::size_t written_of_given_ = 0;
  std::size_t triangles_ = 0;
  bool closed_ = false;
};

}  // namespace pvr
