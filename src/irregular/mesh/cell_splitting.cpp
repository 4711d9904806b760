#include "pvr/irregular/mesh/cell_splitting.hpp"

#include <algorithm>

namespace pvr {
namespace {

// Faces in VTK's local numbering, outward-facing order irrelevant here.
struct CellFaces {
  int count;
  int sizes[6];
  int v[6][4];
};
constexpr CellFaces kHexFaces{
    6, {4, 4, 4, 4, 4, 4}, {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
constexpr CellFaces kWedgeFaces{5, {3, 3, 4, 4, 4}, {{0, 1, 2}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}}};
constexpr CellFaces kPyramidFaces{5, {4, 3, 3, 3, 3}, {{0, 1, 2, 3}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}}};

void add_oriented(std::array<std::uint32_t, 4> t, const std::vector<glm::dvec3>& p,
                  std::vector<std::array<std::uint32_t, 4>>& out, std::size_t& collapsed) {
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (t[std::size_t(i)] == t[std::size_t(j)]) {
        ++collapsed;
        return;
      }
  const glm::dvec3 a = p[t[0]];
  if (glm::dot(p[t[1]] - a, glm::cross(p[t[2]] - a, p[t[3]] - a)) < 0) std::swap(t[2], t[3]);
  out.push_back(t);
}

}  // namespace

bool is_splittable_vtk_cell(int type) { return type >= 10 && type <= 14; }

int vtk_cell_points(int type) {
  switch (type) {
    case 10: return 4;
    case 11:
    case 12: return 8;
    case 13: return 6;
    case 14: return 5;
    default: return 0;
  }
}

std::size_t split_vtk_cell(int type, std::span<const std::uint32_t> points, const std::vector<glm::dvec3>& positions,
                           std::vector<std::array<std::uint32_t, 4>>& out) {
  std::size_t collapsed = 0;
  if (type == 10) {
    // As listed: finish_tet_mesh repairs (and counts) inverted tetrahedra.
    std::array<std::uint32_t, 4> t{points[0], points[1], points[2], points[3]};
    bool repeated = false;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) repeated = repeated || t[std::size_t(i)] == t[std::size_t(j)];
    if (repeated) return 1;
    out.push_back(t);
    return 0;
  }
  std::uint32_t v[8];
  const int n = vtk_cell_points(type);
  for (int i = 0; i < n; ++i) v[i] = points[std::size_t(i)];
  if (type == 11) {  // a voxel lists its corners in x-fastest order; as a hexahedron:
    std::swap(v[2], v[3]);
    std::swap(v[6], v[7]);
  }
  const CellFaces& faces = type == 13 ? kWedgeFaces : type == 14 ? kPyramidFaces : kHexFaces;
  // "Smallest" by position (x, then y, then z; the index breaks ties): the same
  // for every cell sharing a face, even cells of pieces that number their points apart.
  const auto precedes = [&](std::uint32_t a, std::uint32_t b) {
    const glm::dvec3 &pa = positions[a], &pb = positions[b];
    if (pa.x != pb.x) return pa.x < pb.x;
    if (pa.y != pb.y) return pa.y < pb.y;
    if (pa.z != pb.z) return pa.z < pb.z;
    return a < b;
  };
  const std::uint32_t apex = *std::min_element(v, v + n, precedes);
  for (int f = 0; f < faces.count; ++f) {
    const int* fv = faces.v[f];
    const int size = faces.sizes[f];
    bool has_apex = false;
    for (int i = 0; i < size; ++i) has_apex = has_apex || v[fv[i]] == apex;
    if (has_apex) continue;
    if (size == 3) {
      add_oriented({apex, v[fv[0]], v[fv[1]], v[fv[2]]}, positions, out, collapsed);
      continue;
    }
    // The diagonal through the face's smallest vertex.
    int m = 0;
    for (int i = 1; i < 4; ++i)
      if (precedes(v[fv[i]], v[fv[m]])) m = i;
    const std::uint32_t a = v[fv[m]], b = v[fv[(m + 1) % 4]], c = v[fv[(m + 2) % 4]], d = v[fv[(m + 3) % 4]];
    add_oriented({apex, a, b, c}, positions, out, collapsed);
    add_oriented({apex, a, c, d}, positions, out, collapsed);
  }
  return collapsed;
}

}  // namespace pvr
