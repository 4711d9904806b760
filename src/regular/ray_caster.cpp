#include "pvr/regular/ray_caster.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>

#include <omp.h>

#include "pvr/core/error.hpp"
#include "pvr/regular/supervoxel_traversal.hpp"
#include "pvr/regular/trilinear.hpp"

namespace pvr {
namespace {

constexpr int kTile = 16;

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

// Parameter interval of the ray inside [0, hi] (voxel-index box); false if it misses.
bool clip_to_box(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& hi, double& t0, double& t1) {
  t0 = 0.0;  // nothing behind the ray's origin
  t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < 0.0 || o[a] > hi[a]) return false;
      continue;
    }
    double ta = (0.0 - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1;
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

}  // namespace

RayCaster::RayCaster(const Volume& volume, const TransferFunction& tf, const RenderSettings& settings)
    : volume_(volume),
      tf_(tf),
      settings_(settings.reference ? settings.reference_version() : settings),
      table_(tf, settings_.step, settings_.exponential),
      grid_(volume, settings.supervoxel) {
  settings_.validate();
  grid_.classify([this](float lo, float hi) { return table_.opacity_nonzero_in(lo, hi); });
}

double RayCaster::bounding_radius() const { return 0.5 * glm::length(volume_.physical_extent()); }

Camera RayCaster::camera(const CameraSpec& spec, int width, int height) const {
  return Camera(spec, bounding_radius(), width, height);
}

std::size_t RayCaster::bytes() const { return table_.bytes() + grid_.bytes(); }

Image RayCaster::render(const Camera& camera, FrameStats* stats, const ProgressCallback& progress) const {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  Image image(camera.width(), camera.height());
  FrameStats s;
  dispatch_render(camera, image, s, progress);
  s.full_supervoxels = grid_.full_count();
  s.supervoxels = grid_.size();
  s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  s.cpu_seconds = process_cpu_seconds() - cpu_start;
  if (stats) *stats = s;
  return image;
}

void RayCaster::dispatch_render(const Camera& camera, Image& image, FrameStats& s,
                                const ProgressCallback& progress) const {
  // One instantiation per mode, so the per-sample loop carries no mode tests.
  const auto by_shading = [&]<class Real, class Classifier, bool kPresence>(const Classifier& classify) {
    switch (settings_.shading) {
      case Shading::None: render_tiles<Real, Classifier, Shading::None, kPresence>(camera, classify, image, s, progress); break;
      case Shading::Phong: render_tiles<Real, Classifier, Shading::Phong, kPresence>(camera, classify, image, s, progress); break;
      case Shading::PhongSobel: render_tiles<Real, Classifier, Shading::PhongSobel, kPresence>(camera, classify, image, s, progress); break;
    }
  };
  if (settings_.reference) {
    by_shading.template operator()<double, ExactClassifier, false>(ExactClassifier{tf_, settings_.step});
  } else if (settings_.presence) {
    by_shading.template operator()<float, TableClassifier, true>(TableClassifier{table_});
  } else {
    by_shading.template operator()<float, TableClassifier, false>(TableClassifier{table_});
  }
}

template <class Real, class Classifier, Shading kShading, bool kPresence>
void RayCaster::render_tiles(const Camera& camera, const Classifier& classify, Image& image, FrameStats& stats,
                             const ProgressCallback& progress) const {
  const VolumeSampler<Real> sampler(volume_);
  const glm::dvec3 half_extent = glm::dvec3(volume_.dims - 1) * 0.5;
  const glm::dvec3 inv_spacing = 1.0 / volume_.spacing;
  const glm::dvec3 box_hi = glm::dvec3(volume_.dims - 1);
  const double dt = settings_.step * volume_.voxel_unit();  // world units between samples
  const bool use_ert = settings_.ert < 1.0;
  const Real ert = Real(settings_.ert);

  const int tiles_x = (image.width() + kTile - 1) / kTile, tiles_y = (image.height() + kTile - 1) / kTile;
  const int tile_count = tiles_x * tiles_y;
  std::atomic<int> tiles_done{0};
  std::uint64_t rays = 0, samples = 0, early = 0;

#pragma omp parallel for schedule(dynamic, 1) reduction(+ : rays, samples, early)
  for (int tile = 0; tile < tile_count; ++tile) {
    const int x0 = (tile % tiles_x) * kTile, y0 = (tile / tiles_x) * kTile;
    const int x1 = std::min(x0 + kTile, image.width()), y1 = std::min(y0 + kTile, image.height());
    for (int py = y0; py < y1; ++py) {
      for (int px = x0; px < x1; ++px) {
        const Ray ray = camera.ray(px + 0.5, py + 0.5);
        const glm::dvec3 o = ray.origin * inv_spacing + half_extent;  // voxel-index space
        const glm::dvec3 d = ray.direction * inv_spacing;
        double t_enter, t_exit;
        if (!clip_to_box(o, d, box_hi, t_enter, t_exit)) continue;
        ++rays;
        const long k_first = long(std::ceil(t_enter / dt - 0.5)), k_last = long(std::floor(t_exit / dt - 0.5));
        const Real ox = Real(o.x), oy = Real(o.y), oz = Real(o.z);
        const Real dx = Real(d.x), dy = Real(d.y), dz = Real(d.z);
        const Real world_dir[3] = {Real(ray.direction.x), Real(ray.direction.y), Real(ray.direction.z)};
        Real ar = 0, ag = 0, ab = 0, aa = 0;
        bool terminated = false;

        // Samples k in [ka, kb]; false once the ray is opaque enough to stop.
        const auto march = [&](long ka, long kb) -> bool {
          samples += std::uint64_t(kb - ka + 1);
          for (long k = ka; k <= kb; ++k) {
            // Each position from k alone (no running sum): every traversal that
            // takes sample k takes it at bit-identical coordinates.
            const Real t = (Real(k) + Real(0.5)) * Real(dt);
            const Real sx = ox + dx * t, sy = oy + dy * t, sz = oz + dz * t;
            const ClassifiedSample<Real> c = classify(sampler.sample_inside(sx, sy, sz));
            if (!(c.alpha > Real(0))) continue;
            const Real alpha = c.alpha;
            Real r = c.r, g = c.g, b = c.b;
            if constexpr (kShading != Shading::None) {
              Real grad[3];
              if constexpr (kShading == Shading::Phong) sampler.gradient(sx, sy, sz, grad);
              else sampler.sobel_gradient(sx, sy, sz, grad);
              for (int a = 0; a < 3; ++a) grad[a] *= Real(inv_spacing[a]);
              phong(r, g, b, grad, world_dir);
            }
            const Real w = alpha * (Real(1) - aa);
            ar += r * w;
            ag += g * w;
            ab += b * w;
            aa += w;
            if (use_ert && aa >= ert) {
              samples -= std::uint64_t(kb - k);  // not taken after all
              terminated = true;
              return false;
            }
          }
          return true;
        };

        if constexpr (kPresence) {
          long next_k = k_first;
          for_each_full_interval(grid_, o, d, t_enter, t_exit, [&](double ta, double tb) {
            // Widen by a hair so a sample on a shared face is never lost to rounding.
            const long ka = std::max(next_k, long(std::ceil(ta / dt - 0.5 - 1e-6)));
            const long kb = std::min(k_last, long(std::floor(tb / dt - 0.5 + 1e-6)));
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
    const int done = ++tiles_done;
    if (progress && omp_get_thread_num() == 0) progress(std::size_t(done), std::size_t(tile_count));
  }
  stats.rays += rays;
  stats.samples += samples;
  stats.rays_terminated_early += early;
  if (progress) progress(std::size_t(tile_count), std::size_t(tile_count));
}

}  // namespace pvr
