#pragma once
// Streams a TIN to OBJ, PLY (ASCII) or OFF as its triangles are made: memory
// holds only the map from grid points to vertex numbers, never the triangles.
// PLY and OFF put counts in their headers, so their vertices and faces go to
// two temporary files first, joined under the header by close().
// A vertex is "x y z": x the column, y the row counted from the DEM's first
// row, z the height; with georef, x and y are map coordinates instead.
#include <cstdio>
#include <string>
#include <unordered_map>

#include <glm/glm.hpp>

#include "pvr/io/height_field.hpp"

namespace pvr {

class TinWriter {
 public:
  TinWriter(const std::string& path, const HeightField& dem, bool georef = false);
  ~TinWriter();
  TinWriter(const TinWriter&) = delete;
  TinWriter& operator=(const TinWriter&) = delete;

  // A triangle of grid points, counter-clockwise in (column, row).
  void add_triangle(glm::ivec2 a, glm::ivec2 b, glm::ivec2 c);
  void close();  // completes the file; throws Error on an I/O failure

  std::size_t vertex_count() const { return ids_.size(); }
  std::size_t triangle_count() const { return triangles_; }

 private:
  enum class Format { Obj, Ply, Off };
  std::size_t vertex(glm::ivec2 p);

  const HeightField& dem_;
  std::string path_;
  Format format_;
  bool georef_;
  std::FILE* main_ = nullptr;     // OBJ: the file; PLY/OFF: vertices
  std::FILE* faces_ = nullptr;    // PLY/OFF only
  std::unordered_map<std::uint64_t, std::size_t> ids_;
  std::size_t triangles_ = 0;
  bool closed_ = false;
};

}  // namespace pvr
