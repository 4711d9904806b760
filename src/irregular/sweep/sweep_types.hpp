#pragma once
// What the sweep-plane caster's parts share (internal to irregular/): the
// sweep's events and their order, an active tetrahedron, a face's segment on a
// scanline and the depth order of two segments.
#include <cstdint>

#include "pvr/irregular/sweep/mesh_camera.hpp"

namespace pvr::sweep_detail {

// Sweep order: screen y, then vertex index (the computational tie-break).
struct Event {
  double y;
  std::uint32_t vertex;
  std::uint32_t tet;  // one incident to it: where the walk around it starts (vertex_star.hpp)
};
inline bool before(double ya, std::uint32_t va, double yb, std::uint32_t vb) {
  return ya < yb || (ya == yb && va < vb);
}
struct LaterEvent {  // makes std::push_heap a min-heap
  bool operator()(const Event& a, const Event& b) const { return before(b.y, b.vertex, a.y, a.vertex); }
};

constexpr std::uint32_t kNoPlace = 0xffffffffu;

// An active tetrahedron keeps its vertices' screen coordinates and scalar
// attributes (only the active ones have a transformed copy), and their sweep order.
struct ActiveTet {
  std::uint32_t tet;
  std::uint8_t order[4];  // local vertex indices in sweep order; order[3] is the last
  ScreenVertex s[4];
  double q[4];  // the scalar's screen attribute (MeshCamera::attribute)
  std::uint32_t place[4] = {kNoPlace, kNoPlace, kNoPlace,
                            kNoPlace};  // DepthOrder::Coherent: face k's place on the last scanline
};

// Local edges (i, j), i < j, numbered 0..5; and a face's edges (faces as kFaceVertices).
constexpr int kEdgeIndex[4][4] = {{-1, 0, 1, 2}, {0, -1, 3, 4}, {1, 3, -1, 5}, {2, 4, 5, -1}};
constexpr int kEdgeEnds[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

// A face's slice on the current scanline: (x, w, q) at both ends, x0 < x1.
// What a pixel reads comes first (48 bytes of the 72), so it mostly lies in one cache line.
struct Segment {
  double x0, w0, q0, slope_w, slope_q;  // the far end is x1 along the slopes
  std::int32_t tet_a, tet_b;            // the face's tetrahedra (tet_a its owner, tet_b -1 on the boundary)
  double x1;
  int first, last;     // pixels covered, first..last
  std::uint32_t slot;  // its tetrahedron's place in the active list (fixed during a scanline), and face
  std::uint8_t k;
  std::uint32_t face() const { return std::uint32_t(tet_a) * 4 + k; }  // the last tie-break
  double w(double px) const { return px == x0 ? w0 : w0 + (px - x0) * slope_w; }
  double q(double px) const { return px == x0 ? q0 : q0 + (px - x0) * slope_q; }
};

// Depth order of two segments covering the same pixel. Faces of a valid mesh
// do not cross, so the order is the same all along the x-range both cover;
// it is decided in the middle of that range, away from the end points they
// may share (where their depths tie or round either way: comparing there by
// slope would need to know whether the point starts or ends them). Faces in
// one plane fall back to the face number, a consistent computational order.
inline bool in_front(const Segment& a, const Segment& b) {
  const double middle = 0.5 * (std::max(a.x0, b.x0) + std::min(a.x1, b.x1));
  const double wa = a.w0 + (middle - a.x0) * a.slope_w, wb = b.w0 + (middle - b.x0) * b.slope_w;
  if (wa != wb) return wa < wb;
  return a.face() < b.face();
}

struct Crossing {
  double x, w, q;
};

constexpr int kFaceVertices[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

}  // namespace pvr::sweep_detail
