#include "pvr/core/view_order.hpp"

namespace pvr {

bool lower_child_in_front(const BspTree& tree, int node, const Camera& camera, glm::dvec3 spacing) {
  const BspNode& n = tree.nodes[std::size_t(node)];
  const int a = n.axis;
  if (camera.projection() == Projection::Orthographic) return camera.forward()[a] > 0.0;
  // The eye in global voxel-index coordinates against the cut plane.
  const double eye = camera.eye()[a] / spacing[a] + 0.5 * (tree.dims[a] - 1);
  return eye < double(n.cut * tree.supervoxel);
}

std::vector<int> leaves_front_to_back(const BspTree& tree, const Camera& camera, glm::dvec3 spacing) {
  std::vector<int> order, stack{0};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    const BspNode& node = tree.nodes[std::size_t(n)];
    if (node.axis < 0) {
      order.push_back(node.leaf);
      continue;
    }
    const bool lower_front = lower_child_in_front(tree, n, camera, spacing);
    stack.push_back(node.children[lower_front ? 1 : 0]);  // back pushed first, popped last
    stack.push_back(node.children[lower_front ? 0 : 1]);
  }
  return order;
}

}  // namespace pvr
