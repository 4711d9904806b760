#include "pvr/irregular/mesh_render_settings.hpp"

#include <cmath>

#include "pvr/core/error.hpp"

namespace pvr {

void MeshRenderSettings::validate() const {
  if (threads < 0 || threads > 1024) throw InputError("--threads must be in 0..1024 (0: all cores)");
  if (!(unit_length >= 0.0) || !std::isfinite(unit_length)) throw InputError("--unit-length must be a positive number");
  if (!(ert > 0.0) || !std::isfinite(ert)) throw InputError("--ert must be a number in (0, 1] (1 or more: never terminate)");
}

std::string to_string(SegmentIntegration m) { return kSegmentIntegrationNames.name(m); }
std::string to_string(DepthOrder o) { return kDepthOrderNames.name(o); }
std::string to_string(SliceUpdate u) { return kSliceUpdateNames.name(u); }

}  // namespace pvr
