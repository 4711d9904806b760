#pragma once
// The packets' path of a tile (ray_caster.cpp): its rays set up and, with PARC,
// given their runs of stretches through full supervoxels — from a walk of
// their own, or from their beam's (ray_beams.hpp) — then integrated eight at a
// time (preintegrated_packets.hpp). Pre-integrated, unshaded rays only.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "preintegrated_packets.hpp"
#include "pvr/regular/supervoxel_grid.hpp"
#include "pvr/regular/supervoxel_traversal.hpp"
#include "ray_beams.hpp"
#include "region_ray.hpp"

namespace pvr::beams {

inline constexpr int kTile = 16;  // the caster's tiles: 16x16 pixels

#ifdef PVR_RAY_PACKETS

// How the caster makes a frame's rays (its callables, so both paths make them alike):
// clip(px, py, RegionRay&) -> whether it meets the region; to_index_space(Ray) ->
// {origin, direction} in voxel-index space; first_sample_at(t); axis_ray(x, y),
// the ray through a point of the tiles' rectangle.
template <class Clip, class ToIndexSpace, class FirstSampleAt, class AxisRay>
struct RayGeometry {
  const Clip& clip;
  const ToIndexSpace& to_index_space;
  const FirstSampleAt& first_sample_at;
  const AxisRay& axis_ray;
};

// What every tile of a frame shares.
template <class Voxel, class Geometry>
struct FrameBeams {
  const Geometry& rays;
  const SupervoxelGrid& grid;       // the caster's
  const SupervoxelGrid* beam_grid;  // the beams' (dilated by one supervoxel); null: each ray walks
  int beam_k;                       // its supervoxels' edge
  glm::dvec3 block_offset;
  const packets::Trilinear8<Voxel>& sample8;
  const PreintegratedTable& table;
  double dt;
  bool use_ert;
  float ert;
  bool prefetch;
};

// The rays of pixels [x0, x1) x [y0, y1) of the tile into `tile_rays` (with
// PARC, each ray's runs), integrated into `image`; `beam_runs` is scratch.
template <bool kPresence, class Voxel, class Geometry>
void cast_tile_in_packets(const FrameBeams<Voxel, Geometry>& f, packets::TileRays& tile_rays,
                          std::vector<std::pair<double, double>>& beam_runs, int x0, int y0, int x1, int y1,
                          Image& image, std::uint64_t& ray_count, std::uint64_t& sample_count,
                          std::uint64_t& early_count) {
  tile_rays.clear();
  // A ray and, with PARC, the stretches of the full-supervoxel runs [ta, tb]
  // for_each_run yields (from the stretch holding ta).
  const auto add_ray = [&](const RegionRay& rr, int px, int py, auto&& for_each_run) {
    ++ray_count;
    packets::TileRay r{px,
                       py,
                       float(rr.o.x),
                       float(rr.o.y),
                       float(rr.o.z),
                       float(rr.d.x),
                       float(rr.d.y),
                       float(rr.d.z),
                       float(rr.t_enter),
                       float(rr.t_exit),
                       int(rr.k_first),
                       int(rr.k_last),
                       tile_rays.begin_ray(),
                       0};
    long next = rr.k_first - 1;
    if constexpr (kPresence) {
      for_each_run([&](double ta, double tb) {
        tile_rays.add_run(f.rays.first_sample_at(ta) - 1, f.rays.first_sample_at(tb) - 1, rr.k_last, next);
        return true;
      });
    } else {
      tile_rays.add_run(rr.k_first - 1, rr.k_last, rr.k_last, next);
    }
    r.run_end = int(tile_rays.runs.size());
    tile_rays.rays.push_back(r);
  };
  const auto own_walk = [&](const RegionRay& rr) {
    return [&](auto&& visit) {
      for_each_full_interval(f.grid, rr.o - f.block_offset, rr.d, rr.t_enter, rr.t_exit, visit);
    };
  };
  if (!kPresence || !f.beam_grid) {
    RegionRay rr;
    for (int py = y0; py < y1; ++py)
      for (int px = x0; px < x1; ++px)
        if (f.rays.clip(px, py, rr)) add_ray(rr, px, py, own_walk(rr));
  } else {
    // The tile's rays first; then beams, from the whole tile down to squares
    // narrow enough for the dilated grid.
    RegionRay tile_ray[kTile * kTile];
    bool hit[kTile * kTile];
    for (int py = y0; py < y1; ++py)
      for (int px = x0; px < x1; ++px) {
        const int i = (py - y0) * kTile + px - x0;
        hit[i] = f.rays.clip(px, py, tile_ray[i]);
      }
    const auto cast_beam = [&](int bx, int by, int side, auto&& self) -> void {
      const int bx1 = std::min(bx + side, x1), by1 = std::min(by + side, y1);
      double t0 = INFINITY, t1 = -INFINITY, spread = 0.0;
      // The axis: the ray through the beam's centre (which may miss the region).
      const auto [axis_o, axis_d] = f.rays.to_index_space(f.rays.axis_ray(0.5 * (bx + bx1), 0.5 * (by + by1)));
      for (int py = by; py < by1; ++py)
        for (int px = bx; px < bx1; ++px)
          if (const int i = (py - y0) * kTile + px - x0; hit[i]) {
            const RegionRay& rr = tile_ray[i];
            t0 = std::min(t0, rr.t_enter), t1 = std::max(t1, rr.t_exit);
            spread = std::max(spread, beams::spread(axis_o, axis_d, rr.o, rr.d, rr.t_enter, rr.t_exit));
          }
      if (!(t0 < t1)) return;  // no ray of the square meets the region
      const bool fits = within_one_supervoxel(spread, f.beam_k);
      if (!fits && side > kSmallest) {
        const int half = side / 2;
        for (int q = 0; q < 4; ++q) {
          const int qx = bx + (q & 1) * half, qy = by + (q >> 1) * half;
          if (qx < x1 && qy < y1) self(qx, qy, half, self);
        }
        return;
      }
      beam_runs.clear();
      if (fits) {
        const glm::dvec3 o = axis_o - f.block_offset + glm::dvec3(f.beam_k);  // in the dilated grid's coordinates
        if (clip_to_grid(o, axis_d, glm::dvec3(f.beam_grid->counts() * f.beam_k), t0, t1)) {
          // Widened by a hair: the runs' ends round as the axis's positions do, not as each ray's.
          const double hair = 1e-9 * std::max(1.0, std::abs(t1));
          for_each_full_interval(*f.beam_grid, o, axis_d, t0, t1, [&](double ta, double tb) {
            beam_runs.push_back({ta - hair, tb + hair});
            return true;
          });
        }
      }
      for (int py = by; py < by1; ++py)
        for (int px = bx; px < bx1; ++px)
          if (const int i = (py - y0) * kTile + px - x0; hit[i]) {
            if (!fits) add_ray(tile_ray[i], px, py, own_walk(tile_ray[i]));  // too wide: each ray walks
            else
              add_ray(tile_ray[i], px, py, [&](auto&& visit) {
                for (const auto& [ta, tb] : beam_runs) visit(ta, tb);
              });
          }
    };
    cast_beam(x0, y0, kTile, cast_beam);
  }
  packets::PacketStats ps;
  packets::integrate_tile(tile_rays, f.sample8, f.table, float(f.dt), f.use_ert, f.ert, f.prefetch, image, ps);
  sample_count += ps.samples;
  early_count += ps.terminated_early;
}
#endif  // PVR_RAY_PACKETS

}  // namespace pvr::beams
