#include "pvr/irregular/parallel/mesh_partition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "pvr/core/error.hpp"

namespace pvr {
namespace {

// A tetrahedron's sweep cost in units of one ray integration: its events and
// activation; the rays it integrates (its projected area in pixels: the pixel
// centres it covers, on average); and its share of the pixels its sub-mesh
// covers (each pixel's ray set-up, depth order and stencils: its volume over
// the mesh's depth, in pixels, is the share of the pixels it covers that no
// other tetrahedron behind or before it covers too). Fitted to eight ranks'
// sweep CPU times on the Blunt Fin (about 0.94 us an activation, 0.086 us an
// integration, 3.3 us a covered pixel); scripts/bench.sh irregular-mpi
// measures the balance it gives.
constexpr double kActivationCost = 11.0, kPixelCost = 1.0, kCoveredPixelCost = 38.0;
// SliceUpdate::Buckets: a tetrahedron between two scanlines is only filed (its
// vertices' y read once a frame), about 1/40 of an activation.
constexpr double kFilingCost = 0.3;

// Whether some scanline (MeshCamera::sample_y) lies in [top, bottom): the buckets' rule.
bool cut_by_a_scanline(double top, double bottom) {
  if (!std::isfinite(top) || !std::isfinite(bottom)) return true;  // behind a perspective eye: costed as activated
  constexpr int kFar = 1 << 30;
  return MeshCamera::first_row_at_or_below(top, -kFar, kFar) < MeshCamera::first_row_at_or_below(bottom, -kFar, kFar);
}

double projected_area(const glm::dvec2* s) {
  double twice = 0;
  for (int k = 0; k < 4; ++k) {
    const glm::dvec2 a = s[(k + 1) % 4], b = s[(k + 2) % 4], c = s[(k + 3) % 4];
    twice += std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  }
  return 0.25 * twice;  // every point of the projection is covered by two faces, each half its cross product
}

// Cuts boxes at weighted quantiles of points: the vertices (weight 1 each),
// or the tetrahedra's centroids weighted by their work.
struct Splitter {
  const std::vector<glm::dvec3>& points;
  const std::vector<double>& weights;  // empty: 1 each
  glm::dvec3 lo, extent;               // the root box
  MeshPartition& out;

  double plane_abs(int axis, int cut) const { return lo[axis] + extent[axis] * (double(cut) / kMeshCutGrid); }
  double weight(std::uint32_t v) const { return weights.empty() ? 1.0 : weights[v]; }

  // Splits node (its points in `verts`) into `leaves` leaves.
  void split(int node, std::vector<std::uint32_t>& verts, int leaves) {
    BspTree& tree = out.tree;
    if (leaves == 1) {
      tree.nodes[std::size_t(node)].leaf = int(tree.leaves.size());
      tree.leaves.push_back(node);
      return;
    }
    const glm::ivec3 nlo = tree.nodes[std::size_t(node)].lo, nhi = tree.nodes[std::size_t(node)].hi;
    // Longest axis in world units; one too thin to cut on the grid gives way to the next.
    int axes[3] = {0, 1, 2};
    const auto world_extent = [&](int a) { return extent[a] * double(nhi[a] - nlo[a]) / kMeshCutGrid; };
    std::sort(axes, axes + 3, [&](int a, int b) {
      return world_extent(a) > world_extent(b) || (world_extent(a) == world_extent(b) && a < b);
    });
    int axis = -1;
    for (int a : axes) {
      if (nhi[a] - nlo[a] >= 2 && extent[a] > 0) {
        axis = a;
        break;
      }
    }
    PVR_CHECK(axis >= 0, "mesh partition: a box of the cut grid is too thin to cut");
    const int lower_leaves = leaves / 2, upper_leaves = leaves - lower_leaves;
    const double fraction = double(lower_leaves) / leaves;
    // The weighted quantile of the vertices along the axis; an empty box is cut in proportion.
    int cut = nlo[axis] + int(std::lround(fraction * (nhi[axis] - nlo[axis])));
    if (!verts.empty()) {
      std::sort(verts.begin(), verts.end(), [&](std::uint32_t a, std::uint32_t b) {
        const double pa = points[a][axis], pb = points[b][axis];
        return pa < pb || (pa == pb && a < b);
      });
      double total = 0;
      for (std::uint32_t v : verts) total += weight(v);
      double below = 0;
      std::size_t k = 0;
      while (k < verts.size() && below + 0.5 * weight(verts[k]) < fraction * total) below += weight(verts[k++]);
      // The cut between vertex k - 1 and vertex k (k vertices below), on the grid.
      const double hi_pos = k < verts.size() ? points[verts[k]][axis] : lo[axis] + extent[axis];
      const double lo_pos = k > 0 ? points[verts[k - 1]][axis] : hi_pos;
      const double at = 0.5 * (lo_pos + hi_pos);
      cut = int(std::lround((at - lo[axis]) / extent[axis] * kMeshCutGrid));
    }
    cut = std::clamp(cut, nlo[axis] + 1, nhi[axis] - 1);
    const double plane = plane_abs(axis, cut);
    std::vector<std::uint32_t> lower, upper;
    for (std::uint32_t v : verts) (points[v][axis] >= plane ? upper : lower).push_back(v);
    verts.clear();
    verts.shrink_to_fit();

    const int li = tree.split_node(node, axis, cut);
    split(li, lower, lower_leaves);
    split(li + 1, upper, upper_leaves);
  }
};

}  // namespace

void RegionTree::along_ray(const MeshCamera& camera, double px, double py, std::vector<Span>& spans) const {
  spans.clear();
  const Camera& cam = camera.camera();
  const Ray ray = cam.ray(px, py);
  const bool perspective = camera.perspective();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Depth-first, the child the ray meets first pushed last (popped first).
  struct Item {
    int node;
    double w0, w1;
  };
  Item stack[64];
  int top = 0;
  stack[top++] = {0, -kInf, kInf};
  while (top > 0) {
    const Item it = stack[--top];
    const Node& n = nodes[std::size_t(it.node)];
    if (n.axis < 0) {
      if (it.w0 < it.w1 || spans.empty()) spans.push_back({n.leaf, it.w1});
      continue;
    }
    const double d = ray.direction[n.axis], o = ray.origin[n.axis];
    int first, second;
    double w_cut;
    if (d == 0.0) {  // along the plane: one side throughout
      stack[top++] = {n.children[o >= n.plane ? 1 : 0], it.w0, it.w1};
      continue;
    }
    first = d > 0 ? 0 : 1, second = 1 - first;
    const double u = (n.plane - o) / d;
    const double z = glm::dot(ray.origin + u * ray.direction - cam.eye(), cam.forward());
    if (perspective && !(z > 0.0)) {  // the plane is crossed behind the eye: the visible ray is on the far side
      stack[top++] = {n.children[second], it.w0, it.w1};
      continue;
    }
    w_cut = perspective ? -1.0 / z : z;
    const double mid = std::clamp(w_cut, it.w0, it.w1);
    stack[top++] = {n.children[second], mid, it.w1};
    stack[top++] = {n.children[first], it.w0, mid};
  }
  // Empty stretches were skipped: the last span runs to infinity.
  spans.back().w_end = kInf;
}

std::vector<double> sweep_work_weights(const TetMesh& mesh, const std::vector<MeshCamera>& views, SliceUpdate slices) {
  std::vector<double> weights(mesh.tets.size(), 0.0);
  std::vector<ScreenVertex> screen(mesh.positions.size());
  const double share = 1.0 / double(std::max<std::size_t>(1, views.size()));
  for (const MeshCamera& camera : views) {
    const glm::dvec3 right = camera.camera().right(), up = camera.camera().up(), forward = camera.camera().forward();
    const glm::dvec3 extent = mesh.hi - mesh.lo;
    const double depth =
        std::abs(forward.x) * extent.x + std::abs(forward.y) * extent.y + std::abs(forward.z) * extent.z;
    for (std::size_t v = 0; v < screen.size(); ++v) screen[v] = camera.screen(mesh.positions[v]);
    for (std::size_t i = 0; i < mesh.tets.size(); ++i) {
      const auto& t = mesh.tets[i];
      glm::dvec2 px[4], world[4];
      for (int k = 0; k < 4; ++k) {
        const glm::dvec3 p = mesh.positions[t[std::size_t(k)]] - mesh.lo;
        px[k] = {screen[t[std::size_t(k)]].x, screen[t[std::size_t(k)]].y};
        world[k] = {glm::dot(p, right), glm::dot(p, up)};
      }
      const glm::dvec3 a = mesh.positions[t[0]];
      const double volume =
          std::abs(glm::dot(mesh.positions[t[1]] - a, glm::cross(mesh.positions[t[2]] - a, mesh.positions[t[3]] - a))) /
          6.0;
      const double area = projected_area(px), area_world = projected_area(world);
      // Its share of covered pixels: its extent along the ray (volume / world area) over the mesh's depth, times its
      // pixels.
      const double covered = area_world > 0 && depth > 0 ? area * (volume / area_world) / depth : 0.0;
      double top = px[0].y, bottom = px[0].y;
      for (int k = 1; k < 4; ++k) top = std::min(top, px[k].y), bottom = std::max(bottom, px[k].y);
      const bool activated = slices != SliceUpdate::Buckets || cut_by_a_scanline(top, bottom);
      double cost = (activated ? kActivationCost : kFilingCost) + kPixelCost * area + kCoveredPixelCost * covered;
      if (!std::isfinite(cost)) cost = kActivationCost;  // behind a perspective eye: not drawn
      weights[i] += share * cost;
    }
  }
  return weights;
}

int MeshLeafLocator::leaf_of(const glm::dvec3& p) const {
  int n = 0;
  while (nodes[std::size_t(n)].axis >= 0) {
    const Node& node = nodes[std::size_t(n)];
    n = node.children[p[node.axis] >= node.plane ? 1 : 0];
  }
  return nodes[std::size_t(n)].leaf;
}

int MeshLeafLocator::leaf_of_tet(const int leaf_of[4]) const {
  int count[4] = {0, 0, 0, 0};
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j) count[k] += leaf_of[j] == leaf_of[k];
  int best = 0;
  for (int k = 1; k < 4; ++k)
    if (count[k] > count[best] || (count[k] == count[best] && leaf_of[k] < leaf_of[best])) best = k;
  return leaf_of[best];
}

int MeshLeafLocator::leaf_of_tet(const std::array<glm::dvec3, 4>& corners) const {
  const int leaves[4] = {leaf_of(corners[0]), leaf_of(corners[1]), leaf_of(corners[2]), leaf_of(corners[3])};
  return leaf_of_tet(leaves);
}

MeshPartition partition_mesh(const TetMesh& mesh, int leaves, const std::vector<double>& tet_weights) {
  if (leaves < 1) throw InputError("a mesh partition needs at least one leaf");
  PVR_CHECK(tet_weights.empty() || tet_weights.size() == mesh.tets.size(),
            "mesh partition: one weight per tetrahedron");
  MeshPartition out;
  glm::dvec3 extent = mesh.hi - mesh.lo;
  for (int a = 0; a < 3; ++a)
    if (!(extent[a] > 0)) extent[a] = 1.0;  // an empty or flat mesh still gets a grid
  out.centre = 0.5 * (mesh.lo + mesh.hi);
  out.dims = glm::ivec3(kMeshCutGrid + 1);
  out.spacing = extent / double(kMeshCutGrid);
  out.tree.supervoxel = 1;
  out.tree.dims = out.dims;
  BspNode root;
  root.hi = glm::ivec3(kMeshCutGrid);
  out.tree.nodes.push_back(root);
  // The points the cuts balance: the vertices, or the weighted tetrahedra's centroids.
  std::vector<glm::dvec3> centroids;
  if (!tet_weights.empty()) {
    centroids.reserve(mesh.tets.size());
    for (const auto& t : mesh.tets)
      centroids.push_back(0.25 *
                          (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]] + mesh.positions[t[3]]));
  }
  const std::vector<glm::dvec3>& points = tet_weights.empty() ? mesh.positions : centroids;
  Splitter splitter{points, tet_weights, mesh.lo, extent, out};
  std::vector<std::uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  splitter.split(0, order, leaves);
  centroids = {};
  for (const BspNode& n : out.tree.nodes) {
    MeshLeafLocator::Node l;
    l.axis = n.axis, l.leaf = n.leaf;
    l.children[0] = n.children[0], l.children[1] = n.children[1];
    if (n.axis >= 0) l.plane = splitter.plane_abs(n.axis, n.cut);
    out.locator.nodes.push_back(l);
  }
  for (int l = 0; l < leaves; ++l) {
    const BspNode& n = out.tree.nodes[std::size_t(out.tree.leaves[std::size_t(l)])];
    glm::dvec3 lo, hi;
    for (int a = 0; a < 3; ++a) lo[a] = splitter.plane_abs(a, n.lo[a]), hi[a] = splitter.plane_abs(a, n.hi[a]);
    out.leaf_boxes.emplace_back(lo, hi);
  }
  // Each vertex in the box holding it (a vertex on a plane above it).
  std::vector<int> vertex_leaf(mesh.positions.size());
  for (std::size_t v = 0; v < vertex_leaf.size(); ++v) vertex_leaf[v] = out.locator.leaf_of(mesh.positions[v]);

  // Each tetrahedron to the leaf holding most of its vertices, ties to the lowest.
  out.leaf_tets.assign(std::size_t(leaves), {});
  for (std::uint32_t t = 0; t < mesh.tets.size(); ++t) {
    int leaf_of[4];
    for (int k = 0; k < 4; ++k) leaf_of[k] = vertex_leaf[mesh.tets[t][std::size_t(k)]];
    out.leaf_tets[std::size_t(out.locator.leaf_of_tet(leaf_of))].push_back(t);
  }
  // Counts up the tree: tetrahedra and the vertices they use.
  std::vector<std::uint32_t> stamp(mesh.positions.size(), 0xffffffffu);
  for (int l = 0; l < leaves; ++l) {
    std::uint64_t used = 0;
    for (std::uint32_t t : out.leaf_tets[std::size_t(l)])
      for (std::uint32_t v : mesh.tets[t])
        if (stamp[v] != std::uint32_t(l)) stamp[v] = std::uint32_t(l), ++used;
    for (int n = out.tree.leaves[std::size_t(l)]; n >= 0; n = out.tree.nodes[std::size_t(n)].parent) {
      out.tree.nodes[std::size_t(n)].full += out.leaf_tets[std::size_t(l)].size();
      out.tree.nodes[std::size_t(n)].vertices += used;
    }
  }
  // The planes in the camera's coordinates.
  out.regions.leaves = leaves;
  for (const BspNode& n : out.tree.nodes) {
    RegionTree::Node r;
    r.axis = n.axis, r.leaf = n.leaf;
    r.children[0] = n.children[0], r.children[1] = n.children[1];
    if (n.axis >= 0) r.plane = splitter.plane_abs(n.axis, n.cut) - out.centre[n.axis];
    out.regions.nodes.push_back(r);
  }
  return out;
}

TetMesh extract_sub_mesh(const TetMesh& mesh, const std::vector<std::uint32_t>& tets) {
  std::vector<std::uint32_t> used;
  used.reserve(tets.size() * 2);
  for (std::uint32_t t : tets)
    for (std::uint32_t v : mesh.tets[t]) used.push_back(v);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  TetMesh sub;
  sub.description = mesh.description;
  sub.positions.reserve(used.size());
  sub.scalars.reserve(used.size());
  for (std::uint32_t v : used) {
    sub.positions.push_back(mesh.positions[v]);
    sub.scalars.push_back(mesh.scalars[v]);
  }
  const auto renumber = [&](std::uint32_t v) {
    return std::uint32_t(std::lower_bound(used.begin(), used.end(), v) - used.begin());
  };
  sub.tets.reserve(tets.size());
  for (std::uint32_t t : tets) {
    const auto& tet = mesh.tets[t];
    sub.tets.push_back({renumber(tet[0]), renumber(tet[1]), renumber(tet[2]), renumber(tet[3])});
  }
  return sub;
}

std::uint64_t predicted_mesh_bytes(std::uint64_t tets, std::uint64_t vertices) {
  // As TetMesh::bytes: per tetrahedron its vertices and neighbours; per vertex
  // position, scalar and (at most) an external entry with its tetrahedron. The
  // fans of pinched vertices (8 bytes each) are rare and left out.
  return tets * (16 + 16) + vertices * (24 + 8 + 4 + 4);
}

}  // namespace pvr
