#pragma once
// A pixel's ray in global voxel-index space, clipped to a caster's region: the
// parameters [t_enter, t_exit) and the lattice samples k_first..k_last in them.
// All ray geometry is in global coordinates, so every block of a partitioned
// volume computes the same parameters and samples for a pixel (ray_caster.cpp
// clips them; the packets' beams, beam_tiles.hpp, take them as they come).
#include <glm/glm.hpp>

#include "pvr/core/camera.hpp"

namespace pvr {

struct RegionRay {
  Ray world;
  glm::dvec3 o, d;
  double t_enter, t_exit;
  long k_first, k_last;
};

}  // namespace pvr
