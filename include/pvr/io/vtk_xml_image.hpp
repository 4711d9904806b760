#pragma once
// Regular grids in VTK's XML formats: .vti (ImageData, one or more pieces in one
// file) and .pvti (PImageData: an index of piece files, as each simulation rank
// wrote its part). The index is read alone, so a rendering rank can read only
// the pieces that overlap its block of voxels (read_vtk_image_block).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "pvr/core/volume.hpp"

namespace pvr {

using VtkExtent = std::array<long long, 6>;  // x0 x1 y0 y1 z0 z1, inclusive point indices

struct VtkImagePiece {
  VtkExtent extent{};
  std::string file;       // the .vti holding it
  int piece_in_file = 0;  // which <Piece> of that file
};

struct VtkImageIndex {
  std::string path;  // the .vti or .pvti
  VtkExtent whole_extent{};
  glm::dvec3 spacing{1.0};  // along the file's index axes
  // The Direction matrix, a signed permutation of the axes: world axis a runs
  // along the file's index axis axis[a], reversed when flip[a]. Volumes are
  // stored in world axis order.
  std::array<int, 3> axis{0, 1, 2};
  std::array<bool, 3> flip{false, false, false};
  std::string array;  // the point-data array rendered
  std::vector<VtkImagePiece> pieces;

  glm::ivec3 dims() const;  // points, in world axis order
  glm::dvec3 world_spacing() const;
  // The piece's points as world-order indices of the whole grid, inclusive.
  void piece_box(const VtkImagePiece& piece, glm::ivec3& lo, glm::ivec3& hi) const;
};

// Files and bytes a read took: --stats reports them per rank.
struct PieceReads {
  std::vector<std::string> files;
  std::uint64_t bytes = 0;
};

// The index of a .vti or .pvti: extents, spacing, direction and the pieces,
// with `array` (or, when empty, the active scalars or the first one-component
// point-data array) chosen and checked to be there.
VtkImageIndex read_vtk_image_index(const std::string& path, const std::string& array);

// Points lo..hi (world-order indices of the whole grid, inclusive) read from the
// pieces that overlap them, and only those; every point must be in some piece.
// With `only_piece`, from that piece alone (lo..hi its piece_box).
Volume read_vtk_image_block(const VtkImageIndex& index, glm::ivec3 lo, glm::ivec3 hi, PieceReads* reads = nullptr,
                            int only_piece = -1);

// The index of one grid written in parts, a .vti each (a time step's parts in
// a .pvd): their pieces in one whole extent, the union of theirs (the parts'
// extents are in one index space, as VTK's piece writers give them); spacing,
// direction and the array must agree. `name` stands for the whole in messages.
VtkImageIndex read_vtk_image_parts_index(const std::vector<std::string>& files, const std::string& array,
                                         const std::string& name);

// Whether `path` names a .pvti or .pvtu: pieces a pipeline's ranks can read in place.
bool is_vtk_piece_index(const std::string& path);

// The whole grid.
Volume read_vtk_image(const std::string& path, const std::string& array);

}  // namespace pvr
