#pragma once
// The project's own default data: a deterministic procedural field with
// structure and empty space, in any size, so the demo and the scale
// benchmarks need nothing from outside.
//
// "blobs": sixteen Gaussian "atoms" with a rippled interior and a torus
// around them, values in [0, 255], exactly 0 far from the structures (about
// 80% of the voxels are empty; the interesting material is where a scientist's
// would be: scattered and uneven, so content-based balancing matters).
#include <string>

#include "pvr/core/volume.hpp"

namespace pvr {

Volume make_blobs_volume(glm::ivec3 dims);

// Parses "gen:NAME:SIZE" with SIZE "N" (cube) or "NXxNYxNZ"; throws InputError.
Volume make_procedural_volume(const std::string& spec);

}  // namespace pvr
