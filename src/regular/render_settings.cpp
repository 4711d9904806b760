#include "pvr/regular/render_settings.hpp"

#include <algorithm>
#include <cmath>

#include "pvr/core/error.hpp"

namespace pvr {

RenderSettings RenderSettings::reference_version() const {
  RenderSettings r = *this;
  r.reference = true;
  r.step = std::min(step, 1.0 / 16.0);
  r.exponential = ExponentialModel::Exact;
  r.ert = 1.0;
  r.presence = false;
  r.classification = Classification::Post;  // per-sample and exact at the reference's step
  r.voxels = VoxelPrecision::Stored;
  return r;
}

void RenderSettings::validate() const {
  if (!(step > 0.0) || !std::isfinite(step) || step > 1000.0) {
    throw InputError("step must be a positive number of voxels (at most 1000), found " + std::to_string(step));
  }
  if (supervoxel < 1 || supervoxel > 1024) {
    throw InputError("supervoxel size must be in 1..1024, found " + std::to_string(supervoxel));
  }
  if (!(ert > 0.0) || !(ert <= 1.0)) {
    throw InputError("early-termination threshold must be in (0, 1] (1 disables it), found " + std::to_string(ert));
  }
  if (classification == Classification::Preintegrated && exponential == ExponentialModel::Taylor && !reference) {
    throw InputError("pre-integrated classification integrates each step exactly: the Taylor exponential does not apply "
                     "(use --exp exact, or --classification post)");
  }
}

std::string to_string(Shading s) { return kShadingNames.name(s); }
std::string to_string(ExponentialModel m) { return kExponentialModelNames.name(m); }
std::string to_string(Classification c) { return kClassificationNames.name(c); }
std::string to_string(VoxelPrecision v) { return kVoxelPrecisionNames.name(v); }

}  // namespace pvr
