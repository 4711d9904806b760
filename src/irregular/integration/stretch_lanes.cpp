// SegmentIntegrator's batches: a ray's stretches integrated before any is
// composited. The midpoint rule runs four stretches to an AVX2 register, as
// integrate_midpoint does one: the control points' piece found by comparisons,
// not a search, its values permuted out of one register a quantity (blended,
// for more than four pieces), and opacity_of_depth's series in lanes. The
// other modes, and transfer functions of more than 16 points, go one by one.
#include "pvr/irregular/integration/segment_integration.hpp"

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
  const __m256d small =
      _mm256_and_pd(_mm256_cmp_pd(d, broadcast(0.25), _CMP_LT_OQ), _mm256_cmp_pd(d, broadcast(-0.25), _CMP_GT_OQ));
  const __m256d d2 = _mm256_mul_pd(d, d), d4 = _mm256_mul_pd(d2, d2), d8 = _mm256_mul_pd(d4, d4);
  const auto term = [&](double c0, double c1) { return _mm256_fnmadd_pd(d, broadcast(c1), broadcast(c0)); };
  const __m256d p0 = term(1, 1.0 / 2), p1 = term(1.0 / 6, 1.0 / 24), p2 = term(1.0 / 120, 1.0 / 720);
  const __m256d p3 = term(1.0 / 5040, 1.0 / 40320), p4 = term(1.0 / 362880, 1.0 / 3628800);
  const __m256d p5 = term(1.0 / 39916800, 1.0 / 479001600);
  const __m256d sum =
      _mm256_add_pd(_mm256_add_pd(_mm256_fmadd_pd(p1, d2, p0), _mm256_mul_pd(_mm256_fmadd_pd(p3, d2, p2), d4)),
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
  if (mode_ == SegmentIntegration::Midpoint && pieces_) {
    const PieceTable& table = *pieces_;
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
          front_part[k - done] = batch.s_front[k], back_part[k - done] = batch.s_back[k],
                         length_part[k - done] = batch.length[k];
        s0 = _mm256_load_pd(front_part), s1 = _mm256_load_pd(back_part), length = _mm256_load_pd(length_part);
      }
      const __m256d s = _mm256_mul_pd(broadcast(0.5), _mm256_add_pd(s0, s1));
      // ExtinctionModel::at: the piece from the last control point at or below s to the next.
      __m256d scalar, per, r, g, b, e, dr, dg, db, de;
      if (table.pieces <= 4) {
        // Its index by counting, its values by permuting each table (pairs of 32-bit words a double).
        __m256i piece = _mm256_setzero_si256();
        for (std::size_t p = 1; p < table.pieces; ++p)
          piece =
              _mm256_sub_epi64(piece, _mm256_castpd_si256(_mm256_cmp_pd(s, broadcast(table.scalar[p]), _CMP_GE_OQ)));
        const __m256i twice = _mm256_slli_epi64(piece, 1);
        const __m256i words =
            _mm256_add_epi64(_mm256_or_si256(twice, _mm256_slli_epi64(twice, 32)), _mm256_set1_epi64x(1ll << 32));
        const auto pick = [&](const double* column) {
          return _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(_mm256_load_pd(column)), words));
        };
        scalar = pick(table.scalar), per = pick(table.per_scalar);
        r = pick(table.r), g = pick(table.g), b = pick(table.b), e = pick(table.extinction);
        dr = pick(table.dr), dg = pick(table.dg), db = pick(table.db), de = pick(table.dextinction);
      } else {  // each piece's values blended in where s is at or above its first point
        scalar = broadcast(table.scalar[0]), per = broadcast(table.per_scalar[0]);
        r = broadcast(table.r[0]), g = broadcast(table.g[0]), b = broadcast(table.b[0]),
        e = broadcast(table.extinction[0]);
        dr = broadcast(table.dr[0]), dg = broadcast(table.dg[0]), db = broadcast(table.db[0]),
        de = broadcast(table.dextinction[0]);
        for (std::size_t p = 1; p < table.pieces; ++p) {
          const __m256d at_or_above = _mm256_cmp_pd(s, broadcast(table.scalar[p]), _CMP_GE_OQ);
          const auto take = [&](__m256d& lane, const double* column) {
            lane = _mm256_blendv_pd(lane, broadcast(column[p]), at_or_above);
          };
          take(scalar, table.scalar), take(per, table.per_scalar);
          take(r, table.r), take(g, table.g), take(b, table.b), take(e, table.extinction);
          take(dr, table.dr), take(dg, table.dg), take(db, table.db), take(de, table.dextinction);
        }
      }
      const __m256d t = _mm256_mul_pd(_mm256_sub_pd(s, scalar), per);
      r = _mm256_fmadd_pd(dr, t, r), g = _mm256_fmadd_pd(dg, t, g), b = _mm256_fmadd_pd(db, t, b),
      e = _mm256_fmadd_pd(de, t, e);
      // The ends held: the last point from it on, the first up to it (and for NaN), as at() does.
      const auto hold = [&](const ExtinctionModel::Point& end, __m256d where) {
        r = _mm256_blendv_pd(r, broadcast(end.colour.r), where),
        g = _mm256_blendv_pd(g, broadcast(end.colour.g), where);
        b = _mm256_blendv_pd(b, broadcast(end.colour.b), where),
        e = _mm256_blendv_pd(e, broadcast(end.extinction), where);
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
