#pragma once
// Visibility order of a BSP tree (section 3.3): at each internal node the child
// on the eye's side of the cut plane is in front. For an orthographic view that
// is the side the rays come from; for a perspective view, the side holding the eye.
#include <vector>

#include "pvr/core/bsp_tree.hpp"
#include "pvr/core/camera.hpp"

namespace pvr {

// True when node's lower child (children[0]) is in front of its upper child.
bool lower_child_in_front(const BspTree& tree, int node, const Camera& camera, glm::dvec3 spacing);

// Leaf numbers, front to back.
std::vector<int> leaves_front_to_back(const BspTree& tree, const Camera& camera, glm::dvec3 spacing);

}  // namespace pvr
