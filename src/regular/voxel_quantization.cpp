#include "pvr/regular/voxel_quantization.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"

namespace pvr {

namespace {
constexpr double kLevels = 65535.0;
constexpr double kFinestFeatureInQuanta = 16.0;  // below this the steps of the copy would show
}  // namespace

TransferFunction QuantizedVolume::map(const TransferFunction& tf) const {
  std::vector<ControlPoint> points = tf.points();
  for (ControlPoint& p : points) p.scalar = (p.scalar - offset) * scale;
  return TransferFunction(std::move(points), "transfer function in the 16-bit copy's units");
}

std::optional<QuantizedVolume> quantize_to_u16(const Volume& volume, const TransferFunction& tf) {
  if (volume.type != VoxelType::Float32) return std::nullopt;
  const double lo = volume.min_value, hi = volume.max_value;
  if (!(hi > lo)) return std::nullopt;
  const double quantum = (hi - lo) / kLevels;
  const auto& points = tf.points();
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double a = points[i].scalar, b = points[i + 1].scalar;
    if (b > a && b - a < kFinestFeatureInQuanta * quantum && b >= lo && a <= hi) {
      throw InputError("--voxels u16: the transfer function's points at " + format_real(a) + " and " + format_real(b) +
                       " are closer than " + format_real(kFinestFeatureInQuanta) + " quanta of a 16-bit copy of " +
                       volume.description + " (its range " + format_real(lo) + " .. " + format_real(hi) +
                       ", a quantum " + format_real(quantum) + "): use --voxels stored");
    }
  }
  QuantizedVolume q;
  q.offset = lo;
  q.scale = kLevels / (hi - lo);
  allocate_volume(q.volume, volume.dims, volume.description + " (16-bit copy)", VoxelType::UInt16);
  q.volume.spacing = volume.spacing;
  const float* in = volume.values.data();
  std::uint16_t* out = q.volume.values_u16.data();
  const std::ptrdiff_t n = std::ptrdiff_t(volume.voxel_count());
  const double offset = q.offset, scale = q.scale;
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double v = std::round((double(in[i]) - offset) * scale);
    out[i] = std::uint16_t(std::clamp(v, 0.0, kLevels));
  }
  // The range is known without another pass: min maps to 0 and max to 65535.
  q.volume.min_value = 0.0f;
  q.volume.max_value = float(kLevels);
  q.volume.description = volume.description;
  return q;
}

}  // namespace pvr
