#include "pvr/irregular/mesh/tet_box_tree.hpp"

#include <algorithm>
#include <cmath>

namespace pvr {
namespace {

constexpr std::uint32_t kLeafSize = 8;

struct Builder {
  const std::vector<glm::dvec3>& centroid;
  const std::vector<glm::dvec3>& lo;
  const std::vector<glm::dvec3>& hi;
  std::vector<TetBoxTree::Node>& nodes;
  std::vector<std::uint32_t>& tets;

  // Builds the node for tets[begin, end) at nodes[at].
  void build(std::uint32_t at, std::uint32_t begin, std::uint32_t end) {
    glm::dvec3 box_lo(INFINITY), box_hi(-INFINITY), c_lo(INFINITY), c_hi(-INFINITY);
    for (std::uint32_t i = begin; i < end; ++i) {
      const std::uint32_t t = tets[i];
      box_lo = glm::min(box_lo, lo[t]), box_hi = glm::max(box_hi, hi[t]);
      c_lo = glm::min(c_lo, centroid[t]), c_hi = glm::max(c_hi, centroid[t]);
    }
    nodes[at].centre = 0.5 * (box_lo + box_hi);
    nodes[at].half = 0.5 * (box_hi - box_lo);
    if (end - begin <= kLeafSize) {
      nodes[at].first = begin;
      nodes[at].count = end - begin;
      return;
    }
    // Median split along the centroids' longest axis.
    const glm::dvec3 extent = c_hi - c_lo;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
    const std::uint32_t middle = begin + (end - begin) / 2;
    std::nth_element(tets.begin() + begin, tets.begin() + middle, tets.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) { return centroid[a][axis] < centroid[b][axis]; });
    const auto left = std::uint32_t(nodes.size());
    nodes.resize(nodes.size() + 2);
    nodes[at].first = left;
    nodes[at].count = 0;
    build(left, begin, middle);
    build(left + 1, middle, end);
  }
};

}  // namespace

TetBoxTree::TetBoxTree(const TetMesh& mesh) {
  const std::size_t n = mesh.tets.size();
  if (n == 0) return;
  const glm::dvec3 centre = 0.5 * (mesh.lo + mesh.hi);
  std::vector<glm::dvec3> centroid(n), lo(n), hi(n);
  for (std::size_t t = 0; t < n; ++t) {
    glm::dvec3 a(INFINITY), b(-INFINITY), sum(0);
    for (std::uint32_t v : mesh.tets[t]) {
      const glm::dvec3 p = mesh.positions[v] - centre;
      a = glm::min(a, p), b = glm::max(b, p), sum += p;
    }
    lo[t] = a, hi[t] = b, centroid[t] = 0.25 * sum;
  }
  tets_.resize(n);
  for (std::uint32_t t = 0; t < n; ++t) tets_[t] = t;
  nodes_.reserve(2 * (n / kLeafSize + 1));
  nodes_.resize(1);
  Builder{centroid, lo, hi, nodes_, tets_}.build(0, 0, std::uint32_t(n));
  nodes_.shrink_to_fit();
}

void PlaneSearch::start(const glm::dvec3& normal, double offset, double margin) {
  normal_ = normal, offset_ = offset, margin_ = margin;
  stack_.clear();
  leaf_at_ = leaf_end_ = 0;
  if (!tree_.nodes().empty()) stack_.push_back(0);
}

std::int64_t PlaneSearch::step() {
  if (leaf_at_ < leaf_end_) return tree_.tets()[leaf_at_++];
  if (stack_.empty()) return -1;
  const TetBoxTree::Node& node = tree_.nodes()[stack_.back()];
  stack_.pop_back();
  const double distance = glm::dot(node.centre, normal_) - offset_;
  const double reach = glm::dot(node.half, glm::abs(normal_)) + margin_;
  if (std::abs(distance) > reach) return -1;
  if (node.count) {
    leaf_at_ = node.first;
    leaf_end_ = node.first + node.count;
  } else {
    stack_.push_back(node.first + 1);
    stack_.push_back(node.first);
  }
  return -1;
}

}  // namespace pvr
