#include "pvr/core/bsp_tree.hpp"

#include <algorithm>
#include <limits>
#include <queue>

namespace pvr {

glm::ivec3 BspTree::voxel_lo(int leaf) const { return nodes[std::size_t(leaves[std::size_t(leaf)])].lo * supervoxel; }

glm::ivec3 BspTree::voxel_hi(int leaf) const {
  return glm::min(nodes[std::size_t(leaves[std::size_t(leaf)])].hi * supervoxel, dims - 1);
}

int BspTree::split_node(int node, int axis, int cut) {
  BspNode lower, upper;
  lower.lo = upper.lo = nodes[std::size_t(node)].lo;
  lower.hi = upper.hi = nodes[std::size_t(node)].hi;
  lower.hi[axis] = cut;
  upper.lo[axis] = cut;
  lower.parent = upper.parent = node;
  const int li = int(nodes.size());
  nodes.push_back(lower);
  nodes.push_back(upper);
  BspNode& n = nodes[std::size_t(node)];
  n.axis = axis;
  n.cut = cut;
  n.children[0] = li;
  n.children[1] = li + 1;
  return li;
}

std::vector<int> BspTree::internal_breadth_first() const {
  std::vector<int> order;
  std::queue<int> q;
  q.push(0);
  while (!q.empty()) {
    const int n = q.front();
    q.pop();
    if (nodes[std::size_t(n)].axis < 0) continue;
    order.push_back(n);
    for (int c : nodes[std::size_t(n)].children) q.push(c);
  }
  return order;
}

double BspTree::imbalance() const {
  std::uint64_t lo = std::numeric_limits<std::uint64_t>::max(), hi = 0;
  for (int l : leaves) {
    lo = std::min(lo, nodes[std::size_t(l)].full);
    hi = std::max(hi, nodes[std::size_t(l)].full);
  }
  if (hi == 0) return 1.0;
  return lo == 0 ? std::numeric_limits<double>::infinity() : double(hi) / double(lo);
}

}  // namespace pvr
