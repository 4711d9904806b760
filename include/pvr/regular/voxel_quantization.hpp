#pragma once
// --voxels u16: a float volume's 16-bit copy, quantized over its range, and
// the transfer function mapped to the copy's units. A sample then gathers
// half the bytes, two voxels a load; the price is a quantum of
// (max - min) / 65535 in every voxel, which the caster refuses where the
// transfer function has features that fine.
#include <optional>

#include "pvr/core/transfer_function.hpp"
#include "pvr/core/volume.hpp"

namespace pvr {

struct QuantizedVolume {
  Volume volume;                                           // UInt16: round((value - offset) * scale)
  double offset = 0.0, scale = 1.0;                        // scale = 65535 / (max - min)
  TransferFunction map(const TransferFunction& tf) const;  // the same function of the copy's values
};

// The copy of a Float32 volume with a nonempty range; nullopt for 8- and
// 16-bit volumes (already that compact) and constant ones (nothing to gain).
// Throws InputError when two of tf's control points inside the range are
// closer than 16 quanta, or the copy passes --max-memory.
std::optional<QuantizedVolume> quantize_to_u16(const Volume& volume, const TransferFunction& tf);

}  // namespace pvr
