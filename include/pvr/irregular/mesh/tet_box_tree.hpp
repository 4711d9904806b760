#pragma once
// A bounding-box tree over a mesh's tetrahedra, built once per mesh (not per
// view) for the lock-step slice update (section 4.4's "construct the next
// slice from scratch"): the tetrahedra a scanline's plane cuts are found by
// descending the tree, in resumable steps so that the search can run in
// alternation with the sweep. Boxes are in coordinates relative to the mesh's
// bounding-box centre (as MeshCamera's). Leaves hold up to 8 tetrahedra.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "pvr/irregular/mesh/tet_mesh.hpp"

namespace pvr {

class TetBoxTree {
 public:
  explicit TetBoxTree(const TetMesh& mesh);

  struct Node {
    glm::dvec3 centre, half;  // the box
    std::uint32_t first,
        count;  // a leaf: tets_[first .. first + count); an inner node: count 0, children first, first + 1
  };
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<std::uint32_t>& tets() const { return tets_; }
  std::size_t bytes() const { return nodes_.capacity() * sizeof(Node) + tets_.capacity() * sizeof(std::uint32_t); }

 private:
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> tets_;
};

// One search of the tree for the tetrahedra whose boxes a plane
// dot(p, normal) = offset (within `margin`) cuts, a node or a leaf's
// tetrahedron per step.
class PlaneSearch {
 public:
  explicit PlaneSearch(const TetBoxTree& tree) : tree_(tree) {}
  void start(const glm::dvec3& normal, double offset, double margin);
  bool finished() const { return stack_.empty() && leaf_at_ == leaf_end_; }
  // Advances by one node or candidate; returns a candidate tetrahedron or -1.
  std::int64_t step();

 private:
  const TetBoxTree& tree_;
  std::vector<std::uint32_t> stack_;
  std::uint32_t leaf_at_ = 0, leaf_end_ = 0;
  glm::dvec3 normal_{0};
  double offset_ = 0, margin_ = 0;
};

}  // namespace pvr
