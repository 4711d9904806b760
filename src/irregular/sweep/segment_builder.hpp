#pragma once
// A scanline's segments: where its plane cuts the faces of the active
// tetrahedra, each face once (by the smaller of its two tetrahedra), clipped to
// the pixel centres it covers. The plane cuts a tetrahedron's edges from its
// vertices at or above y to those below (3 or 4 of them); each crossing is
// computed from the edge's upper end, so every face and tetrahedron sharing
// the edge gets the same bits and neighbouring segments meet exactly.
#include <algorithm>
#include <cmath>
#include <vector>

#include "pvr/irregular/mesh/tet_mesh.hpp"
#include "sweep_types.hpp"

namespace pvr::sweep_detail {

class SegmentBuilder {
 public:
  SegmentBuilder(const TetMesh& mesh, int width) : mesh_(mesh), width_(width) {}
  void build(const std::vector<ActiveTet>& active, double y, std::vector<Segment>& segments) const;

 private:
  // The first pixel i in 0..width whose sample_x(i) >= x (width: none); twice a segment, so inline.
  int first_sample_at_or_after(double x) const {
    const double guess = std::ceil(std::clamp(x - MeshCamera::sample_x(0), -1.0, double(width_)));
    int i = std::max(0, int(guess));
    while (i > 0 && MeshCamera::sample_x(i - 1) >= x) --i;  // the same expression as the pixels use
    while (i < width_ && MeshCamera::sample_x(i) < x) ++i;
    return i;
  }
  const TetMesh& mesh_;
  int width_;
};

}  // namespace pvr::sweep_detail
