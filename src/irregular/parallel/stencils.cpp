#include "pvr/irregular/parallel/stencils.hpp"

#include <algorithm>
#include <limits>

namespace pvr {

std::size_t StencilBand::count() const {
  std::size_t n = 0;
  for (const auto& r : rows) n += r.size();
  return n;
}

std::size_t StencilBand::pixels() const {
  std::size_t n = 0;
  for (const auto& r : rows)
    for (std::size_t i = 0; i < r.size(); ++i) n += i == 0 || r[i].x != r[i - 1].x;
  return n;
}

StencilSink::StencilSink(const StencilRouting& to, const MeshCamera& camera, const SegmentIntegrator& integrate,
                         double ert, std::vector<StencilBand>& bands)
    : to_(to), camera_(camera), integrate_(integrate), ert_(ert), bands_(bands) {}

void StencilSink::begin_ray(int x, int row, double secant) {
  x_ = x, row_ = row, secant_ = secant;
  transmission_ = 1.0;
  open_ = false;
  span_ = 0;
  if (to_.regions) {
    to_.regions->along_ray(camera_, MeshCamera::sample_x(x), MeshCamera::sample_y(row), spans_);
  } else {
    spans_.assign(1, {(*to_.row_owner)[std::size_t(row - to_.first_row)], std::numeric_limits<double>::infinity()});
  }
}

void StencilSink::stretch(double w0, double q0, double w1, double q1, double length) {
  while (span_ + 1 < spans_.size() && spans_[span_].w_end <= w0) ++span_;
  double wa = w0, qa = q0;
  for (;;) {
    const RegionTree::Span& span = spans_[span_];
    const bool last = !(span.w_end < w1);  // the rest of the stretch is in this region
    double wb = w1, qb = q1, piece = length;
    if (!last) {  // cut at the region's plane, the attribute affine in w between the ends
      wb = span.w_end;
      qb = q0 + (q1 - q0) * ((wb - w0) / (w1 - w0));
    }
    if (!last || wa != w0) piece = camera_.length(wa, wb, secant_);
    if (piece > 0.0) {
      const Rgba c = integrate_(camera_.scalar(qa, wa), camera_.scalar(qb, wb), piece);
      if (!(open_ && open_leaf_ == span.leaf && open_w1_ == wa)) {
        emit();
        open_ = true, open_leaf_ = span.leaf, open_w0_ = wa, open_colour_ = {};
      }
      composite_over(open_colour_, c);
      open_w1_ = wb;
      transmission_ *= 1.0 - c.a;
    }
    if (last) return;
    wa = wb, qa = qb;
    ++span_;
  }
}

void StencilSink::emit() {
  if (!open_) return;
  open_ = false;
  const Rgba& c = open_colour_;
  if (c.a <= 0.0 && c.r <= 0.0 && c.g <= 0.0 && c.b <= 0.0) return;  // clear space sends nothing
  StencilBand& band = bands_[std::size_t(open_leaf_)];
  band.rows[std::size_t(row_ - band.rect.y0)].push_back(
      {x_, float(open_w0_), float(open_w1_), Pixel{float(c.r), float(c.g), float(c.b), float(c.a)}});
}

void StencilSink::end_ray() { emit(); }

PixelRect stencil_bounds(const std::vector<const StencilBand*>& parts) {
  int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool any = false;
  for (const StencilBand* p : parts)
    for (std::size_t r = 0; r < p->rows.size(); ++r)
      for (const Stencil& s : p->rows[r]) {
        const int y = p->rect.y0 + int(r);
        if (!any) x0 = s.x, x1 = s.x + 1, y0 = y, y1 = y + 1, any = true;
        x0 = std::min(x0, s.x), x1 = std::max(x1, s.x + 1);
        y0 = std::min(y0, y), y1 = std::max(y1, y + 1);
      }
  return any ? PixelRect{x0, y0, x1, y1} : PixelRect{};
}

Image composite_stencils(const std::vector<const StencilBand*>& parts, double ert, PixelRect& rect) {
  rect = {};
  if (parts.empty()) return {};
  const PixelRect band = parts.front()->rect;
  rect = stencil_bounds(parts);
  if (rect.empty()) return {};
  Image image(rect.width(), rect.height());
  std::vector<Stencil> row;
  for (int y = rect.y0; y < rect.y1; ++y) {
    row.clear();
    for (const StencilBand* p : parts) {
      const auto& r = p->rows[std::size_t(y - band.y0)];
      row.insert(row.end(), r.begin(), r.end());
    }
    std::sort(row.begin(), row.end(), [](const Stencil& a, const Stencil& b) {
      if (a.x != b.x) return a.x < b.x;
      if (a.w0 != b.w0) return a.w0 < b.w0;
      return a.w1 < b.w1;
    });
    for (std::size_t i = 0; i < row.size();) {
      const int x = row[i].x;
      Rgba acc;
      for (; i < row.size() && row[i].x == x; ++i) {
        if (acc.a >= ert) continue;
        const Pixel& c = row[i].colour;
        composite_over(acc, Rgba{c.r, c.g, c.b, c.a});
      }
      image.at(x - rect.x0, y - rect.y0) = Pixel{float(acc.r), float(acc.g), float(acc.b), float(acc.a)};
    }
  }
  return image;
}

}  // namespace pvr
