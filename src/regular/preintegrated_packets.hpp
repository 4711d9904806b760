#pragma once
// Pre-integrated, unshaded rays eight at a time (AVX2): the regular caster's
// fast path. One scalar ray costs a stretch's worth of instructions per
// sample (trilinear loads and conversions, the table's index, the
// compositing chain); eight rays in the lanes of one register share them, the
// voxels and table entries come by gathers, and a lane whose ray ends (or
// terminates early) takes the tile's next ray at once, so lanes stay busy
// however different the rays' lengths and PARC runs are.
//
// The rays and their runs of stretches are found first, in scalar code (the
// supervoxel walk is branchy and once per ray); the packets then integrate
// exactly what RayCaster's scalar `integrate` does: stretch j from lattice
// sample j to j + 1, the first and last cut at the region's entry and exit,
// a run's front sampled unless the previous run ended there.
#include <algorithm>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "pvr/core/image.hpp"
#include "pvr/regular/preintegrated_table.hpp"
#include "pvr/regular/trilinear.hpp"

namespace pvr::packets {

// A tile's ray, in global voxel-index space; indices fit an int (the caster
// takes this path only then), so lanes hold them in 32 bits.
struct TileRay {
  int px, py;
  float ox, oy, oz, dx, dy, dz;
  float t_enter, t_exit;
  int k_first, k_last;     // its lattice samples
  int run_begin, run_end;  // its runs of stretches, [begin, end) in TileRays::runs
};

struct StretchRun {
  int j0, j1;  // stretches j0..j1
};

// What one tile integrates; a thread's tiles reuse it.
struct TileRays {
  std::vector<TileRay> rays;
  std::vector<StretchRun> runs;

  void clear() {
    rays.clear();
    runs.clear();
  }
  // Starts the runs of the next ray to be added; returns its run_begin.
  int begin_ray() { return first_run_ = int(runs.size()); }
  // Adds stretches j0..j1 of that ray not taken yet (`next`: the first not
  // taken), clipped to its last stretch k_last, as `integrate` does. A run
  // abutting the previous one extends it: its front is that run's back.
  void add_run(long j0, long j1, long k_last, long& next) {
    j0 = std::max(j0, next);
    j1 = std::min(j1, k_last);
    if (j0 > j1) return;
    next = j1 + 1;
    if (int(runs.size()) > first_run_ && runs.back().j1 + 1 == j0) runs.back().j1 = int(j1);
    else runs.push_back({int(j0), int(j1)});
  }

 private:
  int first_run_ = 0;
};

}  // namespace pvr::packets

#if defined(__AVX2__) && defined(__FMA__)
#define PVR_RAY_PACKETS 1

#include <immintrin.h>

namespace pvr::packets {

// Trilinear samples at eight points, as VolumeSampler::sample_inside.
template <class Voxel>
class Trilinear8 {
 public:
  template <class Real>
  explicit Trilinear8(const VolumeSampler<Real, Voxel>& s)
      : values_(s.values),
        ox_(_mm256_set1_ps(float(s.ox))),
        oy_(_mm256_set1_ps(float(s.oy))),
        oz_(_mm256_set1_ps(float(s.oz))),
        max_ix_(_mm256_set1_epi32(s.nx - 2)),
        max_iy_(_mm256_set1_epi32(s.ny - 2)),
        max_iz_(_mm256_set1_epi32(s.nz - 2)),
        sy_(_mm256_set1_epi32(int(s.sy))),
        sz_(_mm256_set1_epi32(int(s.sz))),
        last_dword_(_mm256_set1_epi32(int(s.sz * std::size_t(s.nz)) - 4)) {}

  // Lanes outside `live` read voxel 0.
  __m256 operator()(__m256 x, __m256 y, __m256 z, __m256i live) const {
    x = _mm256_sub_ps(x, ox_);
    y = _mm256_sub_ps(y, oy_);
    z = _mm256_sub_ps(z, oz_);
    const __m256i ix = _mm256_min_epi32(_mm256_cvttps_epi32(x), max_ix_);
    const __m256i iy = _mm256_min_epi32(_mm256_cvttps_epi32(y), max_iy_);
    const __m256i iz = _mm256_min_epi32(_mm256_cvttps_epi32(z), max_iz_);
    const __m256 fx = _mm256_sub_ps(x, _mm256_cvtepi32_ps(ix));
    const __m256 fy = _mm256_sub_ps(y, _mm256_cvtepi32_ps(iy));
    const __m256 fz = _mm256_sub_ps(z, _mm256_cvtepi32_ps(iz));
    __m256i base = _mm256_add_epi32(_mm256_add_epi32(_mm256_mullo_epi32(iz, sz_), _mm256_mullo_epi32(iy, sy_)), ix);
    base = _mm256_and_si256(base, live);
    const __m256 c00 = along_x(base, fx);
    const __m256 c10 = along_x(_mm256_add_epi32(base, sy_), fx);
    const __m256 c01 = along_x(_mm256_add_epi32(base, sz_), fx);
    const __m256 c11 = along_x(_mm256_add_epi32(base, _mm256_add_epi32(sy_, sz_)), fx);
    const __m256 c0 = lerp(c00, c10, fy), c1 = lerp(c01, c11, fy);
    return lerp(c0, c1, fz);
  }

  // Asks the caches for the four voxel rows a later sample at (x, y, z) reads,
  // in the lanes of `live`: a volume larger than the caches makes every gather
  // wait for memory, and a ray's next samples are known steps ahead.
  void prefetch(__m256 x, __m256 y, __m256 z, __m256i live) const {
    // Clamped as floats, so a position far outside (or NaN) stays in the volume.
    const auto clamp_index = [](__m256 v, __m256 origin, __m256i max_i) {
      const __m256 inside =
          _mm256_min_ps(_mm256_max_ps(_mm256_sub_ps(v, origin), _mm256_setzero_ps()), _mm256_cvtepi32_ps(max_i));
      return _mm256_cvttps_epi32(inside);
    };
    const __m256i ix = clamp_index(x, ox_, max_ix_), iy = clamp_index(y, oy_, max_iy_),
                  iz = clamp_index(z, oz_, max_iz_);
    const __m256i base =
        _mm256_add_epi32(_mm256_add_epi32(_mm256_mullo_epi32(iz, sz_), _mm256_mullo_epi32(iy, sy_)), ix);
    alignas(32) int at[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(at), base);
    const std::ptrdiff_t sy = _mm256_cvtsi256_si32(sy_), sz = _mm256_cvtsi256_si32(sz_);
    for (int bits = _mm256_movemask_ps(_mm256_castsi256_ps(live)); bits; bits &= bits - 1) {
      const Voxel* p = values_ + at[__builtin_ctz(unsigned(bits))];
      _mm_prefetch(reinterpret_cast<const char*>(p), _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(p + sy), _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(p + sz), _MM_HINT_T0);
      _mm_prefetch(reinterpret_cast<const char*>(p + sy + sz), _MM_HINT_T0);
    }
  }

 private:
  static __m256 lerp(__m256 a, __m256 b, __m256 f) { return _mm256_fmadd_ps(_mm256_sub_ps(b, a), f, a); }

  // Voxels i and i + 1 (along x), interpolated at fx.
  __m256 along_x(__m256i i, __m256 fx) const {
    __m256 v0, v1;
    if constexpr (std::is_same_v<Voxel, std::uint8_t>) {
      // A dword holds both bytes; near the array's end it is read from up to
      // two bytes earlier and shifted, so no read passes the end.
      const __m256i q = _mm256_min_epi32(i, last_dword_);
      const __m256i shift = _mm256_slli_epi32(_mm256_sub_epi32(i, q), 3);
      const __m256i w = _mm256_srlv_epi32(_mm256_i32gather_epi32(reinterpret_cast<const int*>(values_), q, 1), shift);
      const __m256i byte = _mm256_set1_epi32(0xFF);
      v0 = _mm256_cvtepi32_ps(_mm256_and_si256(w, byte));
      v1 = _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(w, 8), byte));
    } else if constexpr (std::is_same_v<Voxel, std::uint16_t>) {
      // Voxel i + 1 is never past the end (i is at most the last voxel's index - 1).
      const __m256i w = _mm256_i32gather_epi32(reinterpret_cast<const int*>(values_), i, 2);
      v0 = _mm256_cvtepi32_ps(_mm256_and_si256(w, _mm256_set1_epi32(0xFFFF)));
      v1 = _mm256_cvtepi32_ps(_mm256_srli_epi32(w, 16));
    } else {
      v0 = _mm256_i32gather_ps(values_, i, 4);
      v1 = _mm256_i32gather_ps(values_, _mm256_add_epi32(i, _mm256_set1_epi32(1)), 4);
    }
    return lerp(v0, v1, fx);
  }

  const Voxel* values_;
  __m256 ox_, oy_, oz_;
  __m256i max_ix_, max_iy_, max_iz_, sy_, sz_, last_dword_;
};

// Full steps inside the table, eight at a time (PreintegratedTable::step's
// nearest entry); returns the lanes it could answer (both ends in the table).
class PreintegratedTable8 {
 public:
  explicit PreintegratedTable8(const PreintegratedTable::Lattice& t)
      : entries_(t.entries),
        lo_(_mm256_set1_ps(t.lo)),
        hi_(_mm256_set1_ps(t.hi)),
        scale_(_mm256_set1_ps(t.scale)),
        bins_(_mm256_set1_epi32(t.bins)) {}

  __m256 step(__m256 front, __m256 back, __m256 want, __m256& r, __m256& g, __m256& b, __m256& a) const {
    const __m256 inside = _mm256_and_ps(
        want, _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(front, lo_, _CMP_GE_OQ), _mm256_cmp_ps(front, hi_, _CMP_LE_OQ)),
                            _mm256_and_ps(_mm256_cmp_ps(back, lo_, _CMP_GE_OQ), _mm256_cmp_ps(back, hi_, _CMP_LE_OQ))));
    const __m256 half = _mm256_set1_ps(0.5f);
    const __m256i i = _mm256_cvttps_epi32(_mm256_fmadd_ps(_mm256_sub_ps(front, lo_), scale_, half));
    const __m256i j = _mm256_cvttps_epi32(_mm256_fmadd_ps(_mm256_sub_ps(back, lo_), scale_, half));
    // Four floats an entry; lanes not answered read entry 0.
    alignas(32) int at[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(at),
                       _mm256_and_si256(_mm256_slli_epi32(_mm256_add_epi32(_mm256_mullo_epi32(i, bins_), j), 2),
                                        _mm256_castps_si256(inside)));
    // Each entry by one 16-byte load and the eight transposed, not four gathers
    // (a gather of eight floats costs about as much as eight loads).
    const auto pair = [&](int l) {  // entries l and l + 4, one in each 128-bit half
      return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(entries_ + at[l])),
                                  _mm_loadu_ps(entries_ + at[l + 4]), 1);
    };
    const __m256 e0 = pair(0), e1 = pair(1), e2 = pair(2), e3 = pair(3);
    const __m256 rg01 = _mm256_unpacklo_ps(e0, e1), ba01 = _mm256_unpackhi_ps(e0, e1);
    const __m256 rg23 = _mm256_unpacklo_ps(e2, e3), ba23 = _mm256_unpackhi_ps(e2, e3);
    r = _mm256_shuffle_ps(rg01, rg23, 0x44);
    g = _mm256_shuffle_ps(rg01, rg23, 0xEE);
    b = _mm256_shuffle_ps(ba01, ba23, 0x44);
    a = _mm256_shuffle_ps(ba01, ba23, 0xEE);
    return inside;
  }

 private:
  const float* entries_;
  __m256 lo_, hi_, scale_;
  __m256i bins_;
};

struct PacketStats {
  std::uint64_t samples = 0, terminated_early = 0;
};

// Integrates a tile's rays into `image` (at each ray's px, py), eight lanes at
// a time. dt: the step in world units; with use_ert, a ray stops once its
// opacity reaches ert; with prefetch, each lane's voxels a few steps ahead are
// asked for (worth it only for a volume the caches cannot hold).
template <class Voxel>
void integrate_tile(const TileRays& tile, const Trilinear8<Voxel>& sample, const PreintegratedTable& table, float dt,
                    bool use_ert, float ert, bool prefetch, Image& image, PacketStats& stats) {
  constexpr int kLanes = 8;
  // How far ahead a lane's voxels are asked for: on gen:blobs:512 (float32,
  // 512 MB) 3 steps gained 1.15x, 6 steps 1.2x, 10 and 16 less.
  constexpr float kPrefetchSteps = 6;
  const PreintegratedTable8 table8(table.lattice());
  // The lanes' state lives in memory: lanes change rays and runs one at a time.
  alignas(32) float ox[kLanes], oy[kLanes], oz[kLanes], dx[kLanes], dy[kLanes], dz[kLanes];
  alignas(32) float t_enter[kLanes], t_exit[kLanes], t_prev[kLanes], s_prev[kLanes];
  alignas(32) float acc_r[kLanes], acc_g[kLanes], acc_b[kLanes], acc_a[kLanes];
  alignas(32) int k_first[kLanes], k_last[kLanes], j[kLanes], j_end[kLanes], front[kLanes], live[kLanes];
  int ray_of[kLanes], run_of[kLanes];
  const int ray_count = int(tile.rays.size());
  int next_ray = 0;

  const auto give_next_ray = [&](int l) {
    while (next_ray < ray_count) {
      const int index = next_ray++;
      const TileRay& r = tile.rays[index];
      if (r.run_begin == r.run_end) continue;  // nothing to integrate: the pixel stays clear
      ox[l] = r.ox, oy[l] = r.oy, oz[l] = r.oz, dx[l] = r.dx, dy[l] = r.dy, dz[l] = r.dz;
      t_enter[l] = r.t_enter, t_exit[l] = r.t_exit, k_first[l] = r.k_first, k_last[l] = r.k_last;
      ray_of[l] = index, run_of[l] = r.run_begin;
      j[l] = tile.runs[r.run_begin].j0, j_end[l] = tile.runs[r.run_begin].j1;
      front[l] = -1, live[l] = -1;
      s_prev[l] = t_prev[l] = 0;  // set by the front's sample
      acc_r[l] = acc_g[l] = acc_b[l] = acc_a[l] = 0;
      return;
    }
    // No rays left: an idle lane, sampling voxel 0 and taking no part.
    ox[l] = oy[l] = oz[l] = dx[l] = dy[l] = dz[l] = t_enter[l] = t_exit[l] = s_prev[l] = t_prev[l] = 0;
    k_first[l] = k_last[l] = j[l] = j_end[l] = front[l] = live[l] = 0;
  };
  const auto finish = [&](int l) {
    const TileRay& r = tile.rays[ray_of[l]];
    image.at(r.px, r.py) = {acc_r[l], acc_g[l], acc_b[l], acc_a[l]};
  };
  for (int l = 0; l < kLanes; ++l) give_next_ray(l);

  const auto load = [](const float* p) { return _mm256_load_ps(p); };
  const auto load_i = [](const int* p) { return _mm256_load_si256(reinterpret_cast<const __m256i*>(p)); };
  const auto store_i = [](int* p, __m256i v) { _mm256_store_si256(reinterpret_cast<__m256i*>(p), v); };
  const __m256 step = _mm256_set1_ps(dt), half = _mm256_set1_ps(0.5f), one = _mm256_set1_ps(1.0f),
               opaque = _mm256_set1_ps(ert), zero = _mm256_setzero_ps();
  const __m256 lookahead = _mm256_set1_ps(kPrefetchSteps * dt);
  const __m256i one_i = _mm256_set1_epi32(1);
  for (;;) {
    const __m256i lanes = load_i(live);
    const int live_bits = _mm256_movemask_ps(_mm256_castsi256_ps(lanes));
    if (live_bits == 0) break;
    stats.samples += std::uint64_t(__builtin_popcount(unsigned(live_bits)));
    const __m256i at_front = load_i(front), stretch = load_i(j), kf = load_i(k_first), kl = load_i(k_last);
    // The lattice index sampled: a run's front, else stretch j's back.
    const __m256i k = _mm256_add_epi32(stretch, _mm256_andnot_si256(at_front, one_i));
    // Its ray parameter: before the region's samples its entry, past them its exit.
    __m256 t = _mm256_mul_ps(_mm256_add_ps(_mm256_cvtepi32_ps(k), half), step);
    t = _mm256_blendv_ps(t, load(t_exit), _mm256_castsi256_ps(_mm256_cmpgt_epi32(k, kl)));
    t = _mm256_blendv_ps(t, load(t_enter), _mm256_castsi256_ps(_mm256_cmpgt_epi32(kf, k)));
    const __m256 s = sample(_mm256_fmadd_ps(load(dx), t, load(ox)), _mm256_fmadd_ps(load(dy), t, load(oy)),
                            _mm256_fmadd_ps(load(dz), t, load(oz)), lanes);
    if (prefetch) {
      const __m256 ahead = _mm256_add_ps(t, lookahead);
      sample.prefetch(_mm256_fmadd_ps(load(dx), ahead, load(ox)), _mm256_fmadd_ps(load(dy), ahead, load(oy)),
                      _mm256_fmadd_ps(load(dz), ahead, load(oz)), lanes);
    }

    // Stretch j, from s_prev at t_prev to s at t, in the lanes not at a run's front:
    // full steps from the table eight at a time, the region's cut ends and
    // scalars beyond the table one lane at a time.
    const __m256i stretching_i = _mm256_andnot_si256(at_front, lanes);
    const __m256 stretching = _mm256_castsi256_ps(stretching_i);
    const __m256 full_step =
        _mm256_castsi256_ps(_mm256_andnot_si256(_mm256_cmpgt_epi32(kf, stretch), _mm256_cmpgt_epi32(kl, stretch)));
    const __m256 front_s = load(s_prev);
    __m256 er, eg, eb, ea;
    const __m256 answered = table8.step(front_s, s, _mm256_and_ps(stretching, full_step), er, eg, eb, ea);
    if (int rest = _mm256_movemask_ps(_mm256_andnot_ps(answered, stretching))) {
      alignas(32) float r[kLanes], g[kLanes], b[kLanes], a[kLanes], back_s[kLanes], back_t[kLanes];
      _mm256_store_ps(r, er), _mm256_store_ps(g, eg), _mm256_store_ps(b, eb), _mm256_store_ps(a, ea);
      _mm256_store_ps(back_s, s), _mm256_store_ps(back_t, t);
      for (; rest; rest &= rest - 1) {
        const int l = __builtin_ctz(unsigned(rest));
        const PreintegratedTable::Entry e = (j[l] < k_first[l] || j[l] >= k_last[l])
                                                ? table.stretch(s_prev[l], back_s[l], (back_t[l] - t_prev[l]) / dt)
                                                : table.step(s_prev[l], back_s[l]);
        r[l] = e.r, g[l] = e.g, b[l] = e.b, a[l] = e.alpha;
      }
      er = load(r), eg = load(g), eb = load(b), ea = load(a);
    }
    // Front to back: what the stretch adds where it is not clear (elsewhere nothing).
    const __m256 adds = _mm256_and_ps(stretching, _mm256_cmp_ps(ea, zero, _CMP_GT_OQ));
    __m256 alpha = load(acc_a);
    const __m256 w = _mm256_sub_ps(one, alpha);
    _mm256_store_ps(acc_r, _mm256_fmadd_ps(_mm256_and_ps(er, adds), w, load(acc_r)));
    _mm256_store_ps(acc_g, _mm256_fmadd_ps(_mm256_and_ps(eg, adds), w, load(acc_g)));
    _mm256_store_ps(acc_b, _mm256_fmadd_ps(_mm256_and_ps(eb, adds), w, load(acc_b)));
    alpha = _mm256_fmadd_ps(_mm256_and_ps(ea, adds), w, alpha);
    _mm256_store_ps(acc_a, alpha);
    _mm256_store_ps(s_prev, s);
    _mm256_store_ps(t_prev, t);
    const __m256i next = _mm256_add_epi32(stretch, _mm256_and_si256(stretching_i, one_i));
    store_i(j, next);
    store_i(front, _mm256_setzero_si256());

    // Lanes past their run's last stretch, or opaque enough to stop.
    __m256i attention = _mm256_and_si256(lanes, _mm256_cmpgt_epi32(next, load_i(j_end)));
    if (use_ert)
      attention = _mm256_or_si256(attention,
                                  _mm256_castps_si256(_mm256_and_ps(adds, _mm256_cmp_ps(alpha, opaque, _CMP_GE_OQ))));
    for (int bits = _mm256_movemask_ps(_mm256_castsi256_ps(attention)); bits; bits &= bits - 1) {
      const int l = __builtin_ctz(unsigned(bits));
      const TileRay& r = tile.rays[ray_of[l]];
      if (use_ert && acc_a[l] >= ert) {
        ++stats.terminated_early;
      } else if (++run_of[l] < r.run_end) {  // the next run (runs never abut: its front is sampled)
        j[l] = tile.runs[run_of[l]].j0, j_end[l] = tile.runs[run_of[l]].j1, front[l] = -1;
        continue;
      }
      finish(l);
      give_next_ray(l);
    }
  }
}

}  // namespace pvr::packets

#endif
