#pragma once
// The knobs of the regular-grid ray caster. Each one trades speed for accuracy
// and is measured against the reference mode in docs/performance.md.
#include <cstdint>
#include <string>

#include "pvr/core/enum_names.hpp"
#include "pvr/core/knob_table.hpp"
#include "pvr/core/optical_model.hpp"

namespace pvr {

// None: emission-absorption only ("light", a few operations a sample).
// Phong: central-difference gradient, 6 extra trilinear samples ("medium").
// PhongSobel: 3x3x3 Sobel gradient, 26 extra samples ("heavy"): smoother
// normals on noisy data, and the heavy load of the dissertation's Figure 12.
enum class Shading { None, Phong, PhongSobel };
inline constexpr EnumNames<Shading, 3> kShadingNames{
    "shading", {{{Shading::None, "none"}, {Shading::Phong, "phong"}, {Shading::PhongSobel, "phong-sobel"}}}};

// Post: each sample classified through the transfer table, its opacity that of
// one step. Preintegrated: each step from the scalars at its two ends
// (preintegrated_table.hpp), so a sharp transfer function needs no fine step.
enum class Classification { Post, Preintegrated };
inline constexpr EnumNames<Classification, 2> kClassificationNames{
    "classification", {{{Classification::Post, "post"}, {Classification::Preintegrated, "preintegrated"}}}};

// Stored: voxels as the volume holds them. UInt16: a float volume sampled
// from a 16-bit copy quantized over its range (voxel_quantization.hpp): half
// the bytes a sample gathers and two voxels a load, for a quantum of
// (max - min) / 65535; 8- and 16-bit volumes stay as they are.
enum class VoxelPrecision { Stored, UInt16 };
inline constexpr EnumNames<VoxelPrecision, 2> kVoxelPrecisionNames{
    "voxel precision", {{{VoxelPrecision::Stored, "stored"}, {VoxelPrecision::UInt16, "u16"}}}};

struct VolumeRenderSettings {
  double step = 0.5;     // sample spacing, voxel units (the smallest voxel spacing)
  bool presence = true;  // PARC: sample only inside full supervoxels
  int supervoxel = 4;    // supervoxel edge k in voxel cells
  ExponentialModel exponential = ExponentialModel::Exact;
  double ert = 0.995;  // early ray termination once opacity reaches this; >= 1 disables
  Shading shading = Shading::None;
  Classification classification = Classification::Post;
  bool reference = false;  // see reference(): the yardstick for every fast mode
  // Pre-integrated unshaded rays eight at a time where the build has AVX2
  // (preintegrated_packets.hpp); off: one at a time, the same integral.
  bool ray_packets = true;
  VoxelPrecision voxels = VoxelPrecision::Stored;

  // The reference mode: double precision, step <= 1/16 voxel, exact
  // exponentials, exact transfer-function evaluation (no table), no early
  // termination and no presence acceleration (it must not depend on what it judges).
  VolumeRenderSettings reference_version() const;
  // Throws InputError when a knob is out of range (the table's ranges) or two
  // knobs do not go together.
  void validate() const;
};

// The reference mode's step for an asked one: at most 1/16 voxel.
double reference_step(double step);

// The knobs, in their wire order: step, presence, supervoxel, exp, ert, shading,
// reference, classification, ray-packets, voxels.
const KnobTable<VolumeRenderSettings>& volume_knobs();

struct VolumeFrameStats {
  std::uint64_t rays = 0;     // rays that met the volume's box
  std::uint64_t samples = 0;  // trilinear samples taken
  std::uint64_t rays_terminated_early = 0;
  std::uint64_t rays_in_packets = 0;  // of the rays, those cast eight at a time
  std::uint64_t full_supervoxels = 0;
  std::uint64_t supervoxels = 0;
  double wall_seconds = 0;
  double cpu_seconds = 0;
};

std::string to_string(Shading s);
std::string to_string(ExponentialModel m);
std::string to_string(Classification c);
std::string to_string(VoxelPrecision v);

}  // namespace pvr
