#include "pvr/regular/ray_caster.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <tuple>
#include <type_traits>

#include <omp.h>

#include "beam_tiles.hpp"
#include "preintegrated_packets.hpp"
#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/regular/supervoxel_traversal.hpp"
#include "pvr/regular/trilinear.hpp"
#include "region_ray.hpp"

namespace pvr {
namespace {

using beams::kTile;

// Volumes larger than this (half this machine's L3) are sampled with prefetches.
constexpr double kPrefetchAboveBytes = 16.0 * (1 << 20);

template <class Real>
struct ClassifiedSample {
  Real r, g, b, alpha;  // colour and the opacity of one step-long segment
};

// Fast path: the sampled table (float).
struct TableClassifier {
  const TransferTable& table;
  ClassifiedSample<float> operator()(float s) const {
    const TransferTable::Entry e = table.lookup(s);
    return {e.r, e.g, e.b, e.alpha};
  }
};

// Pre-integrated: whole steps from the scalars at their two ends.
struct PreintegratedClassifier {
  const PreintegratedTable& table;
};

// Reference path: the transfer function itself and an exact exponential, in double.
struct ExactClassifier {
  const TransferFunction& tf;
  double step;
  ClassifiedSample<double> operator()(double s) const {
    const ColourOpacity co = tf.evaluate(s);
    return {co.colour.r, co.colour.g, co.colour.b,
            segment_alpha(differential_opacity(co.opacity), step, ExponentialModel::Exact)};
  }
};

// Parameter interval of the ray inside the box [lo, hi]; false if it misses.
// closed_hi[a]: hi is the volume's last face, which belongs to the region
// (otherwise it belongs to the neighbour, for rays lying in the face).
bool clip_to_box(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& lo, const glm::dvec3& hi,
                 const glm::bvec3& closed_hi, double& t0, double& t1) {
  t0 = 0.0;  // nothing behind the ray's origin
  t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < lo[a] || o[a] > hi[a] || (o[a] == hi[a] && !closed_hi[a])) return false;
      continue;
    }
    const double inv = 1.0 / d[a];  // one division, not two: the divider is a ray's costliest unit
    const double ta = (lo[a] - o[a]) * inv, tb = (hi[a] - o[a]) * inv;
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  return t0 <= t1;
}

// How far from the volume's centre rays start: farthest at the image's corners (or at the eye).
double farthest_ray_origin(const Camera& camera) {
  double farthest = 0.0;
  for (const auto& [x, y] :
       {std::pair{0, 0}, {camera.width(), 0}, {0, camera.height()}, {camera.width(), camera.height()}})
    farthest = std::max(farthest, glm::length(camera.ray(x, y).origin));
  return farthest;
}

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Phong with a headlight (light and eye along -direction), two-sided.
template <class Real>
inline void phong(Real& r, Real& g, Real& b, const Real grad[3], const Real dir[3]) {
  constexpr Real ka = Real(0.3), kd = Real(0.7), ks = Real(0.3);
  const Real len2 = grad[0] * grad[0] + grad[1] * grad[1] + grad[2] * grad[2];
  if (!(len2 > Real(1e-12))) return;  // no surface: leave the colour unshaded
  const Real n_dot_l = std::abs(grad[0] * dir[0] + grad[1] * dir[1] + grad[2] * dir[2]) / std::sqrt(len2);
  Real spec = n_dot_l * n_dot_l;  // (N.H)^16 with H = L for a headlight
  spec *= spec;
  spec *= spec;
  spec *= spec;
  const Real diffuse = ka + kd * n_dot_l, highlight = ks * spec;
  r = std::min(Real(1), r * diffuse + highlight);
  g = std::min(Real(1), g * diffuse + highlight);
  b = std::min(Real(1), b * diffuse + highlight);
}

// One shading step: Phong with the field's gradient at (x, y, z) scaled to
// physical units. A function, not a lambda inside the ray loop: as a closure
// captured by the march's closure it cost PARC with the Sobel gradient 27%.
template <Shading kShading, class Sampler, class Real>
inline void shade(const Sampler& sampler, const Real inv_spacing[3], const Real world_dir[3], Real& r, Real& g, Real& b,
                  Real x, Real y, Real z) {
  Real grad[3];
  if constexpr (kShading == Shading::Phong) sampler.gradient(x, y, z, grad);
  else sampler.sobel_gradient(x, y, z, grad);
  for (int a = 0; a < 3; ++a) grad[a] *= inv_spacing[a];
  phong(r, g, b, grad, world_dir);
}

}  // namespace

VolumeBlock VolumeBlock::for_region(glm::ivec3 global_dims, glm::ivec3 region_lo, glm::ivec3 region_hi) {
  VolumeBlock b;
  b.global_dims = global_dims;
  b.region_lo = region_lo;
  b.region_hi = region_hi;
  b.offset = glm::max(region_lo - 1, glm::ivec3(0));
  return b;
}

glm::ivec3 VolumeBlock::block_dims() const { return glm::min(region_hi + 2, global_dims) - offset; }

Volume extract_block(const Volume& whole, const VolumeBlock& block) {
  Volume out;
  const glm::ivec3 n = block.block_dims();
  allocate_volume(out, n, whole.description + " block", whole.type);
  out.spacing = whole.spacing;
  whole.visit([&](const auto* voxels) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(voxels)>>;
    T* dst = typed_voxels<T>(out);
    for (int z = 0; z < n.z; ++z)
      for (int y = 0; y < n.y; ++y) {
        const T* src = voxels + whole.index(block.offset.x, block.offset.y + y, block.offset.z + z);
        std::copy(src, src + n.x, dst + out.index(0, y, z));
      }
  });
  out.update_range();
  out.description = whole.description;
  return out;
}

RayCaster::RayCaster(const Volume& volume, const TransferFunction& tf, const VolumeRenderSettings& settings,
                     std::optional<VolumeBlock> block)
    : quantized_(settings.voxels == VoxelPrecision::UInt16 && !settings.reference ? quantize_to_u16(volume, tf)
                                                                                  : std::nullopt),
      quantized_tf_(quantized_ ? std::optional<TransferFunction>(quantized_->map(tf)) : std::nullopt),
      volume_(quantized_ ? quantized_->volume : volume),
      block_(block.value_or(VolumeBlock::whole(volume.dims))),
      tf_(quantized_tf_ ? *quantized_tf_ : tf),
      settings_(settings.reference ? settings.reference_version() : settings),
      table_(tf_, settings_.step, settings_.exponential),
      grid_(volume_, settings.supervoxel) {
  if (settings_.classification == Classification::Preintegrated && !settings_.reference)
    preintegrated_.emplace(tf_, settings_.step, volume_.min_value, volume_.max_value);
  settings_.validate();
  // Bounded work per ray: a step far below the voxel (or spacings far apart, as the
  // step is in units of the smallest) would take longer than anyone waits.
  const double samples_per_ray = 2.0 * bounding_radius() / (settings_.step * volume_.voxel_unit());
  if (!(samples_per_ray <= double(kMaxSamplesPerRay))) {
    throw InputError("--step " + format_real(settings_.step) + " with spacings " + format_real(volume_.spacing.x) +
                     " " + format_real(volume_.spacing.y) + " " + format_real(volume_.spacing.z) + " takes up to " +
                     format_real(std::round(samples_per_ray)) + " samples per ray, more than the limit of " +
                     std::to_string(kMaxSamplesPerRay) + ": use a larger --step");
  }
  const auto opacity_nonzero = [this](float lo, float hi) { return table_.opacity_nonzero_in(lo, hi); };
  grid_.classify(opacity_nonzero);
#ifdef PVR_RAY_PACKETS
  if (preintegrated_ && settings_.presence && settings_.ray_packets && settings_.shading == Shading::None) {
    const int half = std::max(1, grid_.k() / 2);
    const glm::dvec3 fine_counts = glm::ceil(glm::dvec3(volume_.dims - 1) / double(half));
    if (half < grid_.k() &&
        fine_counts.x * fine_counts.y * fine_counts.z * 2 * sizeof(float) <= beams::kFineBeamGridBytes) {
      SupervoxelGrid fine(volume_, half);
      fine.classify(opacity_nonzero);
      beam_k_ = half, beam_grid_ = fine.dilated(1);
    } else {
      beam_k_ = grid_.k(), beam_grid_ = grid_.dilated(1);
    }
  }
#endif
}

double RayCaster::bounding_radius() const {
  return 0.5 * glm::length(glm::dvec3(block_.global_dims - 1) * volume_.spacing);
}

PixelRect RayCaster::footprint(const Camera& camera) const {
  const PixelRect image{0, 0, camera.width(), camera.height()};
  const glm::dvec3 half = glm::dvec3(block_.global_dims - 1) * 0.5;
  // With presence acceleration only the box of full supervoxels can colour a
  // pixel (outside it every sample's opacity is zero); without, the region.
  glm::ivec3 lo = block_.region_lo, hi = block_.region_hi;
  if (settings_.presence && !settings_.reference) {
    if (grid_.full_count() == 0) return PixelRect{0, 0, 0, 0};
    lo = glm::max(lo, block_.offset + grid_.full_box_lo() * grid_.k());
    hi = glm::min(hi, block_.offset + (grid_.full_box_hi() + 1) * grid_.k());
  }
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 index((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z);
    const auto p = camera.project((index - half) * volume_.spacing);
    if (!p) return image;  // part of the region is behind the eye: take the whole image
    x0 = std::min(x0, p->x);
    y0 = std::min(y0, p->y);
    x1 = std::max(x1, p->x);
    y1 = std::max(y1, p->y);
  }
  const auto to_int = [](double v) { return int(std::clamp(v, -1e6, 1e6)); };
  return PixelRect{to_int(std::floor(x0)) - 1, to_int(std::floor(y0)) - 1, to_int(std::ceil(x1)) + 1,
                   to_int(std::ceil(y1)) + 1}
      .intersect(image);
}

Camera RayCaster::camera(const CameraSpec& spec, int width, int height) const {
  return Camera(spec, bounding_radius(), width, height);
}

std::size_t RayCaster::bytes() const {
  return table_.bytes() + grid_.bytes() + (beam_grid_ ? beam_grid_->bytes() : 0) +
         (preintegrated_ ? preintegrated_->bytes() : 0) + (quantized_ ? quantized_->volume.bytes() : 0);
}

Image RayCaster::render(const Camera& camera, VolumeFrameStats* stats, const ProgressCallback& progress) const {
  return render_rect(camera, PixelRect{0, 0, camera.width(), camera.height()}, stats, progress);
}

Image RayCaster::render_rect(const Camera& camera, PixelRect rect, VolumeFrameStats* stats,
                             const ProgressCallback& progress) const {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  rect = rect.intersect(PixelRect{0, 0, camera.width(), camera.height()});
  check_sample_indices(camera);
  Image image(rect.width(), rect.height());
  VolumeFrameStats s;
  if (!rect.empty()) dispatch_render(camera, rect, image, s, progress);
  s.full_supervoxels = grid_.full_count();
  s.supervoxels = grid_.size();
  s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  s.cpu_seconds = process_cpu_seconds() - cpu_start;
  if (stats) *stats = s;
  return image;
}

double RayCaster::last_sample_index(const Camera& camera) const {
  // Sample k of a ray lies at (k + 1/2) dt from the ray's origin.
  return (farthest_ray_origin(camera) + bounding_radius()) / (settings_.step * volume_.voxel_unit());
}

void RayCaster::check_sample_indices(const Camera& camera) const {
  // k is a long: the farthest a ray can reach inside the volume, over dt, must fit with room to spare.
  const double last_index = last_sample_index(camera);
  if (!(last_index < kMaxSampleIndex)) {
    throw InputError("the view places the volume " + format_real(farthest_ray_origin(camera)) +
                     " units from the rays' origins, " + format_real(last_index) + " sample steps of " +
                     format_real(settings_.step * volume_.voxel_unit()) +
                     ": too far to sample (move the eye closer or change --zoom)");
  }
}

void RayCaster::dispatch_render(const Camera& camera, PixelRect rect, Image& image, VolumeFrameStats& s,
                                const ProgressCallback& progress) const {
  // One instantiation per mode and voxel type, so the per-sample loop carries no mode tests.
  volume_.visit([&](const auto* voxels) {
    using Voxel = std::remove_cv_t<std::remove_pointer_t<decltype(voxels)>>;
    const auto by_shading = [&]<class Real, class Classifier, bool kPresence>(const Classifier& classify) {
      switch (settings_.shading) {
        case Shading::None:
          render_tiles<Real, Voxel, Classifier, Shading::None, kPresence>(camera, rect, classify, image, s, progress);
          break;
        case Shading::Phong:
          render_tiles<Real, Voxel, Classifier, Shading::Phong, kPresence>(camera, rect, classify, image, s, progress);
          break;
        case Shading::PhongSobel:
          render_tiles<Real, Voxel, Classifier, Shading::PhongSobel, kPresence>(camera, rect, classify, image, s,
                                                                                progress);
          break;
      }
    };
    if (settings_.reference) {
      by_shading.template operator()<double, ExactClassifier, false>(ExactClassifier{tf_, settings_.step});
    } else if (preintegrated_) {
      if (settings_.presence)
        by_shading.template operator()<float, PreintegratedClassifier, true>(PreintegratedClassifier{*preintegrated_});
      else
        by_shading.template operator()<float, PreintegratedClassifier, false>(PreintegratedClassifier{*preintegrated_});
    } else if (settings_.presence) {
      by_shading.template operator()<float, TableClassifier, true>(TableClassifier{table_});
    } else {
      by_shading.template operator()<float, TableClassifier, false>(TableClassifier{table_});
    }
  });
}

template <class Real, class Voxel, class Classifier, Shading kShading, bool kPresence>
void RayCaster::render_tiles(const Camera& camera, PixelRect rect, const Classifier& classify, Image& image,
                             VolumeFrameStats& stats, const ProgressCallback& progress) const {
  // All ray geometry is in *global* voxel-index coordinates, so every block of
  // a partitioned volume computes the same parameters and sample positions.
  const VolumeSampler<Real, Voxel> sampler(volume_, block_.offset, block_.global_dims);
  const glm::dvec3 half_extent = glm::dvec3(block_.global_dims - 1) * 0.5;
  const glm::dvec3 inv_spacing = 1.0 / volume_.spacing;
  const Real grad_scale[3] = {Real(inv_spacing.x), Real(inv_spacing.y),
                              Real(inv_spacing.z)};  // index to physical units
  const glm::dvec3 region_lo(block_.region_lo), region_hi(block_.region_hi);
  const glm::dvec3 block_offset(block_.offset);
  const glm::bvec3 closed_hi = glm::equal(block_.region_hi, block_.global_dims - 1);
  const double dt = settings_.step * volume_.voxel_unit();  // world units between samples
  const double inv_dt = 1.0 / dt;  // parameters to sample indices by multiplying: divisions cost a ray dearly
  // The first lattice sample at or after parameter t (sample k lies at (k + 1/2) dt): every
  // region and traversal rounds a parameter to a sample the same way.
  const auto first_sample_at = [inv_dt](double t) { return long(std::ceil(t * inv_dt - 0.5)); };
  const bool use_ert = settings_.ert < 1.0;
  const Real ert = Real(settings_.ert);

  const int tiles_x = (image.width() + kTile - 1) / kTile, tiles_y = (image.height() + kTile - 1) / kTile;
  const int tile_count = tiles_x * tiles_y;
  std::atomic<int> tiles_done{0};
  std::uint64_t rays = 0, samples = 0, early = 0, packed = 0;

  // Pixels outside the region's projected box cast no ray: their rays miss it.
  const PixelRect covered = footprint(camera);

  // Pixel (px, py)'s ray in global voxel-index space, clipped to the region; false if it misses.
  // A world ray's origin and direction in global voxel-index space.
  const auto to_index_space = [&](const Ray& ray) {
    return std::pair{ray.origin * inv_spacing + half_extent, ray.direction * inv_spacing};
  };
  const auto clip_ray = [&](int px, int py, RegionRay& r) {
    r.world = camera.ray(rect.x0 + px + 0.5, rect.y0 + py + 0.5);
    std::tie(r.o, r.d) = to_index_space(r.world);
    if (!clip_to_box(r.o, r.d, region_lo, region_hi, closed_hi, r.t_enter, r.t_exit)) return false;
    // Samples with t in [t_enter, t_exit): a shared face's sample goes to one side only.
    r.k_first = first_sample_at(r.t_enter);
    r.k_last = first_sample_at(r.t_exit) - 1;
    return true;
  };

#ifdef PVR_RAY_PACKETS
  // Pre-integrated unshaded rays go eight at a time (preintegrated_packets.hpp)
  // where sample indices and the block's voxel indices fit the lanes' 32 bits.
  constexpr bool kPacketable = std::is_same_v<Classifier, PreintegratedClassifier> && kShading == Shading::None;
  const bool use_packets = kPacketable && settings_.ray_packets && last_sample_index(camera) < double(1 << 24) &&
                           std::size_t(volume_.dims.x) * volume_.dims.y * volume_.dims.z < (std::size_t(1) << 31);
  const packets::Trilinear8<Voxel> sample8(sampler);
  // Prefetching the voxels pays only where the gathers would wait for memory:
  // on neghip (256 KB) it cost 5-10%, on gen:blobs:512 (512 MB) it gained 1.2x.
  const bool prefetch = double(volume_.voxel_count()) * double(volume_.bytes_per_voxel()) > kPrefetchAboveBytes;
  // The tile's rays and their runs of stretches, then the packets (beam_tiles.hpp).
  const auto axis_ray = [&](double x, double y) { return camera.ray(rect.x0 + x, rect.y0 + y); };
  const beams::RayGeometry geometry{clip_ray, to_index_space, first_sample_at, axis_ray};
  const auto cast_tile_in_packets = [&](packets::TileRays& tile_rays, std::vector<std::pair<double, double>>& beam_runs,
                                        int x0, int y0, int x1, int y1, std::uint64_t& ray_count,
                                        std::uint64_t& sample_count, std::uint64_t& early_count) {
    if constexpr (kPacketable) {
      const beams::FrameBeams<Voxel, std::remove_const_t<decltype(geometry)>> frame{
          geometry,       grid_,        beam_grid_ ? &*beam_grid_ : nullptr,
          beam_k_,        block_offset, sample8,
          classify.table, dt,           use_ert,
          float(ert),     prefetch};
      beams::cast_tile_in_packets<kPresence>(frame, tile_rays, beam_runs, x0, y0, x1, y1, image, ray_count,
                                             sample_count, early_count);
    }
  };
#else
  const bool use_packets = false;
  const auto cast_tile_in_packets = [](packets::TileRays&, std::vector<std::pair<double, double>>&, int, int, int, int,
                                       std::uint64_t&, std::uint64_t&, std::uint64_t&) {};
#endif

#pragma omp parallel reduction(+ : rays, samples, early, packed)
  {
    packets::TileRays tile_rays;                       // the packet path's, reused by this thread's tiles
    std::vector<std::pair<double, double>> beam_runs;  // the packet path's: the runs a beam's axis found
#pragma omp for schedule(dynamic, 1)
    for (int tile = 0; tile < tile_count; ++tile) {
      const int tx = (tile % tiles_x) * kTile, ty = (tile / tiles_x) * kTile;
      const int x0 = std::max(tx, covered.x0 - rect.x0), y0 = std::max(ty, covered.y0 - rect.y0);
      const int x1 = std::min({tx + kTile, image.width(), covered.x1 - rect.x0});
      const int y1 = std::min({ty + kTile, image.height(), covered.y1 - rect.y0});
      if (use_packets) {
        cast_tile_in_packets(tile_rays, beam_runs, x0, y0, x1, y1, packed, samples, early);
      } else {  // one ray at a time
        for (int py = y0; py < y1; ++py) {
          RegionRay rr;
          for (int px = x0; px < x1; ++px) {
            if (!clip_ray(px, py, rr)) continue;
            ++rays;
            const Ray& ray = rr.world;
            const glm::dvec3 &o = rr.o, &d = rr.d;
            const double t_enter = rr.t_enter, t_exit = rr.t_exit;
            const long k_first = rr.k_first, k_last = rr.k_last;
            const Real ox = Real(o.x), oy = Real(o.y), oz = Real(o.z);
            const Real dx = Real(d.x), dy = Real(d.y), dz = Real(d.z);
            const Real world_dir[3] = {Real(ray.direction.x), Real(ray.direction.y), Real(ray.direction.z)};
            Real ar = 0, ag = 0, ab = 0, aa = 0;
            bool terminated = false;

            // Samples k in [ka, kb]; false once the ray is opaque enough to stop.
            const auto march = [&](long ka, long kb) -> bool {
              if constexpr (std::is_same_v<Classifier, PreintegratedClassifier>) return true;  // integrate() instead
              else {
                samples += std::uint64_t(kb - ka + 1);
                // In batches: the batch's trilinear samples are independent of one another
                // and of the compositing chain, so their loads overlap.
                constexpr int kBatch = 8;
                for (long k0 = ka; k0 <= kb; k0 += kBatch) {
                  const int n = int(std::min<long>(kBatch, kb - k0 + 1));
                  Real scalar[kBatch];
                  for (int i = 0; i < n; ++i) {
                    // Each position from k alone (no running sum): every traversal that
                    // takes sample k takes it at bit-identical coordinates.
                    const Real t = (Real(k0 + i) + Real(0.5)) * Real(dt);
                    scalar[i] = sampler.sample_inside(ox + dx * t, oy + dy * t, oz + dz * t);
                  }
                  for (int i = 0; i < n; ++i) {
                    const ClassifiedSample<Real> c = classify(scalar[i]);
                    if (!(c.alpha > Real(0))) continue;
                    const Real alpha = c.alpha;
                    Real r = c.r, g = c.g, b = c.b;
                    if constexpr (kShading != Shading::None) {
                      const Real t = (Real(k0 + i) + Real(0.5)) * Real(dt);
                      shade<kShading>(sampler, grad_scale, world_dir, r, g, b, ox + dx * t, oy + dy * t, oz + dz * t);
                    }
                    const Real w = alpha * (Real(1) - aa);
                    ar += r * w;
                    ag += g * w;
                    ab += b * w;
                    aa += w;
                    if (use_ert && aa >= ert) {
                      samples -= std::uint64_t(kb - (k0 + n - 1));  // the batches not taken
                      terminated = true;
                      return false;
                    }
                  }
                }
                return true;
              }
            };

            // Pre-integrated: the ray in stretches between consecutive lattice samples.
            // Stretch j runs from sample j to sample j + 1; the first (j = k_first - 1)
            // starts where the ray enters the region and the last (j = k_last) ends where
            // it leaves, so neighbouring regions tile the ray without gap or overlap.
            // integrate(j0, j1) takes stretches j0..j1 not taken yet; PARC asks for those
            // touching each run of full supervoxels, empty ones contributing nothing.
            long next_stretch = k_first - 1;
            Real t_prev = 0, s_prev = 0;
            long prev_at = k_first - 2;  // the lattice index whose scalar s_prev holds (k_first - 1: the entry)
            const auto integrate = [&](long j0, long j1) -> bool {
              if constexpr (std::is_same_v<Classifier, PreintegratedClassifier>) {
                j0 = std::max(j0, next_stretch);
                j1 = std::min(j1, k_last);
                if (j0 > j1) return true;
                next_stretch = j1 + 1;
                const auto point = [&](long k) -> Real {  // the ray parameter of stretch k's front
                  return k < k_first ? Real(t_enter) : k > k_last ? Real(t_exit) : (Real(k) + Real(0.5)) * Real(dt);
                };
                if (prev_at != j0) {
                  t_prev = point(j0);
                  s_prev = sampler.sample_inside(ox + dx * t_prev, oy + dy * t_prev, oz + dz * t_prev);
                  ++samples;
                }
                for (long j = j0; j <= j1; ++j) {
                  const Real t = point(j + 1);
                  const Real sx = ox + dx * t, sy = oy + dy * t, sz = oz + dz * t;
                  const Real s_here = sampler.sample_inside(sx, sy, sz);
                  ++samples;
                  const PreintegratedTable::Entry e =
                      (j < k_first || j >= k_last) ? classify.table.stretch(s_prev, s_here, (t - t_prev) / Real(dt))
                                                   : classify.table.step(s_prev, s_here);
                  t_prev = t;
                  s_prev = s_here;
                  prev_at = j + 1;
                  if (!(e.alpha > Real(0))) continue;
                  Real r = e.r, g = e.g, b = e.b;
                  if constexpr (kShading != Shading::None) {  // shaded at the stretch's back end
                    const Real inv = Real(1) / e.alpha;       // shade the colour, not its premultiplied form
                    r *= inv, g *= inv, b *= inv;
                    shade<kShading>(sampler, grad_scale, world_dir, r, g, b, sx, sy, sz);
                    r *= e.alpha, g *= e.alpha, b *= e.alpha;
                  }
                  const Real w = Real(1) - aa;
                  ar += r * w;
                  ag += g * w;
                  ab += b * w;
                  aa += e.alpha * w;
                  if (use_ert && aa >= ert) {
                    terminated = true;
                    return false;
                  }
                }
              }
              return true;
            };

            if constexpr (std::is_same_v<Classifier, PreintegratedClassifier>) {
              if constexpr (kPresence) {
                for_each_full_interval(grid_, o - block_offset, d, t_enter, t_exit, [&](double ta, double tb) {
                  // The run's lattice samples a..b (samples in [ta, tb)), and the stretches touching it.
                  const long a = first_sample_at(ta), b = first_sample_at(tb) - 1;
                  return integrate(a - 1, b);
                });
              } else {
                integrate(k_first - 1, k_last);
              }
            } else if constexpr (kPresence) {
              long next_k = k_first;
              for_each_full_interval(grid_, o - block_offset, d, t_enter, t_exit, [&](double ta, double tb) {
                // Widen by a hair so a sample on a shared face is never lost to rounding.
                const long ka = std::max(next_k, long(std::ceil(ta * inv_dt - 0.5 - 1e-6)));
                const long kb = std::min(k_last, long(std::floor(tb * inv_dt - 0.5 + 1e-6)));
                if (ka > kb) return true;
                next_k = kb + 1;
                return march(ka, kb);
              });
            } else {
              march(k_first, k_last);
            }
            if (terminated) ++early;
            image.at(px, py) = {float(ar), float(ag), float(ab), float(aa)};
          }
        }
      }
      const int done = ++tiles_done;
      if (progress && omp_get_thread_num() == 0) progress(std::size_t(done), std::size_t(tile_count));
    }
  }
  stats.rays += rays + packed;
  stats.rays_in_packets += packed;
  stats.samples += samples;
  stats.rays_terminated_early += early;
  if (progress) progress(std::size_t(tile_count), std::size_t(tile_count));
}

}  // namespace pvr
