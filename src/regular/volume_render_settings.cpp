#include "pvr/regular/volume_render_settings.hpp"

#include <algorithm>
#include <cmath>

#include "pvr/core/error.hpp"
#include "pvr/core/shared_knobs.hpp"

namespace pvr {

// The reference's step: the asked one, but at most 1/16 voxel.
double reference_step(double step) { return std::min(step, 1.0 / 16.0); }

const KnobTable<VolumeRenderSettings>& volume_knobs() {
  using S = VolumeRenderSettings;
  static const KnobTable<S> table({
      real_knob<S>({.name = "step",
                    .help = "Sample step in voxels",
                    .stats = "step",
                    .expected = "a positive number of voxels (at most 1000)"},
                   &S::step, RealRange{0.0, 1000.0, true, false}),
      boolean_knob<S>({.name = "presence", .help = "PARC presence acceleration", .stats = "presence"}, &S::presence),
      integer_knob<S>({.name = "supervoxel",
                       .help = "Supervoxel edge in voxels",
                       .stats = "supervoxel",
                       .expected = "a supervoxel edge in 1..1024 voxels"},
                      &S::supervoxel, 1, 1024),
      choice_knob<S>({.name = "exp", .help = "Exponential model", .stats = "exponential"}, &S::exponential,
                     kExponentialModelNames),
      early_termination_knob<S>(&S::ert),
      choice_knob<S>({.name = "shading", .help = "Shading model", .stats = "shading"}, &S::shading, kShadingNames),
      reference_knob<S>(&S::reference, "High-accuracy reference mode"),
      choice_knob<S>(
          {.name = "classification",
           .help = "post (classify each sample) or preintegrated (each step from the scalars at its two ends)",
           .stats = "classification"},
          &S::classification, kClassificationNames),
      boolean_knob<S>({.name = "ray-packets",
                       .help = "Pre-integrated unshaded rays eight at a time (AVX2 builds); off: one at a time",
                       .stats = "ray_packets"},
                      &S::ray_packets),
      choice_knob<S>({.name = "voxels",
                      .help = "stored, or u16: a float volume sampled from a 16-bit copy quantized over its range",
                      .stats = "voxels"},
                     &S::voxels, kVoxelPrecisionNames),
  });
  return table;
}

VolumeRenderSettings VolumeRenderSettings::reference_version() const {
  VolumeRenderSettings r = *this;
  r.reference = true;
  r.step = reference_step(step);
  r.exponential = ExponentialModel::Exact;
  r.ert = 1.0;
  r.presence = false;
  r.classification = Classification::Post;  // per-sample and exact at the reference's step
  r.voxels = VoxelPrecision::Stored;
  return r;
}

void VolumeRenderSettings::validate() const {
  volume_knobs().check(*this);
  if (classification == Classification::Preintegrated && exponential == ExponentialModel::Taylor && !reference) {
    throw InputError(
        "pre-integrated classification integrates each step exactly: the Taylor exponential does not apply "
        "(use --exp exact, or --classification post)");
  }
}

std::string to_string(Shading s) { return kShadingNames.name(s); }
std::string to_string(ExponentialModel m) { return kExponentialModelNames.name(m); }
std::string to_string(Classification c) { return kClassificationNames.name(c); }
std::string to_string(VoxelPrecision v) { return kVoxelPrecisionNames.name(v); }

}  // namespace pvr
