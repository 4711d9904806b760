// SegmentIntegrator's batches: a ray's stretches integrated before any is
// composited. The midpoint rule runs four stretches to an AVX2 register, as
// integrate_midpoint does one: the control points' piece found by comparisons,
// not a search, its values permuted out of one register a quantity (blended,
// for more than four pieces), and opacity_of_depth's series in lanes. The
// other modes go one by one.
#include "pvr/irregular/segment_integration.hpp"

#include <cmath>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#define PVR_STRETCH_LANES 1
#endif

namespace pvr {

void SegmentIntegrator::integrate_one_by_one(const StretchBatch& batch, int from, StretchColours& out) const {
  for (int i = from; i < batch.size; ++i) {
    const Rgba c = (*this)(batch.s_front[i], batch.s_back[i], batch.length[i]);
    out.r[i] = c.r, out.g[i] = c.g, out.b[i] = c.b, out.a[i] = c.a;
  }
}

#ifdef PVR_STRETCH_LANES
namespace {

__m256d broadcast(double v) { return _mm256_set1_pd(v); }

// opacity_of_depth in four lanes: its series where |depth| < 1/4 (stretches
// about a pixel long), opacity_of_depth itself in the other lanes.
__m256d opacity_lanes(__m256d d) {
  const __m256d small = _mm256_and_pd(_mm256_cmp_pd(d, broadcast(0.25), _CMP_LT_OQ),
                                      _mm256_cmp_pd(d, broadcast(-0.25), _CMP_GT_OQ));
  const __m256d d2 = _mm256_mul_pd(d, d), d4 = _mm256_mul_pd(d2, d2), d8 = _mm256_mul_pd(d4, d4);
  const auto term = [&](double c0, double c1) { return _mm256_fnmadd_pd(d, broadcast(c1), broadcast(c0)); };
  const __m256d p0 = term(1, 1.0 / 2), p1 = term(1.0 / 6, 1.0 / 24), p2 = term(1.0 / 120, 1.0 / 720);
  const __m256d p3 = term(1.0 / 5040, 1.0 / 40320), p4 = term(1.0 / 362880, 1.0 / 3628800);
  const __m256d p5 = term(1.0 / 39916800, 1.0 / 479001600);
  const __m256d sum = _mm256_add_pd(_mm256_add_pd(_mm256_fmadd_pd(p1, d2, p0), _mm256_mul_pd(_mm256_fmadd_pd(p3, d2, p2), d4)),
                                    _mm256_mul_pd(_mm256_fmadd_pd(p5, d2, p4), d8));
  __m256d alpha = _mm256_mul_pd(d, sum);
  if (_mm256_movemask_pd(small) != 0xf) {
    alignas(32) double depth[4], value[4];
    _mm256_store_pd(depth, d), _mm256_store_pd(value, alpha);
    const int lanes = _mm256_movemask_pd(small);
    for (int k = 0; k < 4; ++k)
      if (!((lanes >> k) & 1)) value[k] = opacity_of_depth(depth[k]);
    alpha = _mm256_load_pd(value);
  }
  return alpha;
}

}  // namespace
#endif

void SegmentIntegrator::operator()(const StretchBatch& batch, StretchColours& out) const {
  int done = 0;
#ifdef PVR_STRETCH_LANES
  const auto& points = model_.points();
  const auto& per_scalar = model_.per_scalar();
  // Many control points: the comparisons would cost more than the search.
  constexpr std::size_t kMostPoints = 16;
  if (mode_ == SegmentIntegration::Midpoint && points.size() >= 2 && points.size() <= kMostPoints) {
    const ExtinctionModel::Point& front = points.front();
    const ExtinctionModel::Point& back = points.back();
    for (; done < batch.size; done += 4) {
      __m256d s0, s1, length;
      if (done + 4 <= batch.size) {
        s0 = _mm256_loadu_pd(batch.s_front + done), s1 = _mm256_loadu_pd(batch.s_back + done);
        length = _mm256_loadu_pd(batch.length + done);
      } else {  // the last few, in lanes too: the others of no length
        alignas(32) double front_part[4] = {}, back_part[4] = {}, length_part[4] = {};
        for (int k = done; k < batch.size; ++k)
          front_part[k - done] = batch.s_front[k], back_part[k - done] = batch.s_back[k], length_part[k - done] = batch.length[k];
        s0 = _mm256_load_pd(front_part), s1 = _mm256_load_pd(back_part), length = _mm256_load_pd(length_part);
      }
      const __m256d s = _mm256_mul_pd(broadcast(0.5), _mm256_add_pd(s0, s1));
      // ExtinctionModel::at: the piece from the last control point at or below s to the next.
      __m256d r, g, b, e;
      if (four_pieces_) {
        // Its index by counting, its values by permuting each table (pairs of 32-bit words a double).
        __m256i piece = _mm256_setzero_si256();
        for (std::size_t p = 1; p + 1 < points.size(); ++p)
          piece = _mm256_sub_epi64(piece, _mm256_castpd_si256(_mm256_cmp_pd(s, broadcast(points[p].scalar), _CMP_GE_OQ)));
        const __m256i twice = _mm256_slli_epi64(piece, 1);
        const __m256i words = _mm256_add_epi64(_mm256_or_si256(twice, _mm256_slli_epi64(twice, 32)), _mm256_set1_epi64x(1ll << 32));
        const auto pick = [&](const double* table) {
          return _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(_mm256_load_pd(table)), words));
        };
        const FourPieces& f = *four_pieces_;
        const __m256d t = _mm256_mul_pd(_mm256_sub_pd(s, pick(f.scalar)), pick(f.per_scalar));
        r = _mm256_fmadd_pd(pick(f.dr), t, pick(f.r)), g = _mm256_fmadd_pd(pick(f.dg), t, pick(f.g));
        b = _mm256_fmadd_pd(pick(f.db), t, pick(f.b)), e = _mm256_fmadd_pd(pick(f.dextinction), t, pick(f.extinction));
      } else {
        __m256d a_scalar = broadcast(front.scalar), per = broadcast(per_scalar[0]);
        __m256d a_r = broadcast(front.colour.r), a_g = broadcast(front.colour.g), a_b = broadcast(front.colour.b);
        __m256d a_e = broadcast(front.extinction);
        __m256d b_r = broadcast(points[1].colour.r), b_g = broadcast(points[1].colour.g), b_b = broadcast(points[1].colour.b);
        __m256d b_e = broadcast(points[1].extinction);
        for (std::size_t p = 1; p + 1 < points.size(); ++p) {
          const ExtinctionModel::Point& pa = points[p];
          const ExtinctionModel::Point& pb = points[p + 1];
          const __m256d at_or_above = _mm256_cmp_pd(s, broadcast(pa.scalar), _CMP_GE_OQ);
          const auto take = [&](__m256d& lane, double value) { lane = _mm256_blendv_pd(lane, broadcast(value), at_or_above); };
          take(a_scalar, pa.scalar), take(per, per_scalar[p]);
          take(a_r, pa.colour.r), take(a_g, pa.colour.g), take(a_b, pa.colour.b), take(a_e, pa.extinction);
          take(b_r, pb.colour.r), take(b_g, pb.colour.g), take(b_b, pb.colour.b), take(b_e, pb.extinction);
        }
        const __m256d t = _mm256_mul_pd(_mm256_sub_pd(s, a_scalar), per);
        r = _mm256_fmadd_pd(_mm256_sub_pd(b_r, a_r), t, a_r), g = _mm256_fmadd_pd(_mm256_sub_pd(b_g, a_g), t, a_g);
        b = _mm256_fmadd_pd(_mm256_sub_pd(b_b, a_b), t, a_b), e = _mm256_fmadd_pd(_mm256_sub_pd(b_e, a_e), t, a_e);
      }
      // The ends held: the last point from it on, the first up to it (and for NaN), as at() does.
      const auto hold = [&](const ExtinctionModel::Point& end, __m256d where) {
        r = _mm256_blendv_pd(r, broadcast(end.colour.r), where), g = _mm256_blendv_pd(g, broadcast(end.colour.g), where);
        b = _mm256_blendv_pd(b, broadcast(end.colour.b), where), e = _mm256_blendv_pd(e, broadcast(end.extinction), where);
      };
      hold(back, _mm256_cmp_pd(s, broadcast(back.scalar), _CMP_GE_OQ));
      hold(front, _mm256_cmp_pd(s, broadcast(front.scalar), _CMP_NGT_UQ));
      const __m256d alpha = opacity_lanes(_mm256_mul_pd(e, length));
      // Nothing for no length (integrate_midpoint) or inside a transparent range (operator()).
      __m256d nothing = _mm256_cmp_pd(length, _mm256_setzero_pd(), _CMP_NGT_UQ);
      if (!clear_.empty()) {
        const __m256d lo = _mm256_min_pd(s1, s0), hi = _mm256_max_pd(s1, s0);  // std::min and max's picks, NaN too
        for (const auto& [from, to] : clear_)
          nothing = _mm256_or_pd(nothing, _mm256_and_pd(_mm256_cmp_pd(broadcast(from), lo, _CMP_LE_OQ),
                                                        _mm256_cmp_pd(hi, broadcast(to), _CMP_LE_OQ)));
      }
      _mm256_storeu_pd(out.r + done, _mm256_andnot_pd(nothing, _mm256_mul_pd(r, alpha)));
      _mm256_storeu_pd(out.g + done, _mm256_andnot_pd(nothing, _mm256_mul_pd(g, alpha)));
      _mm256_storeu_pd(out.b + done, _mm256_andnot_pd(nothing, _mm256_mul_pd(b, alpha)));
      _mm256_storeu_pd(out.a + done, _mm256_andnot_pd(nothing, alpha));
    }
  }
#endif
  if (done < batch.size) integrate_one_by_one(batch, done, out);
}

}  // namespace pvr
