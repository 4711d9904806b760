#include "segment_builder.hpp"

#include <algorithm>
#include <cmath>

namespace pvr::sweep_detail {

void SegmentBuilder::build(const std::vector<ActiveTet>& active, double y, std::vector<Segment>& segments) const {
  segments.clear();
  const auto& m = mesh_;
  for (std::uint32_t slot = 0; slot < active.size(); ++slot) {
    const ActiveTet& a = active[slot];
    int above = 0;
    for (int i = 0; i < 4; ++i) above |= (a.s[i].y <= y) << i;
    Crossing edge[6];
    for (int e = 0; e < 6; ++e) {
      int i = kEdgeEnds[e][0], j = kEdgeEnds[e][1];
      if (((above >> i) & 1) == ((above >> j) & 1)) continue;
      if (!((above >> i) & 1)) std::swap(i, j);
      const ScreenVertex& p = a.s[i];
      const ScreenVertex& r = a.s[j];
      const double f = (y - p.y) / (r.y - p.y);
      edge[e] = {p.x + f * (r.x - p.x), p.w + f * (r.w - p.w), a.q[i] + f * (a.q[j] - a.q[i])};
    }
    for (int k = 0; k < 4; ++k) {
      const std::int32_t n = m.neighbours[a.tet][std::size_t(k)];
      if (n >= 0 && std::uint32_t(n) < a.tet) continue;  // the face is the smaller tetrahedron's
      const int* f = kFaceVertices[k];
      const int face_above = ((above >> f[0]) & 1) + ((above >> f[1]) & 1) + ((above >> f[2]) & 1);
      if (face_above == 0 || face_above == 3) continue;
      // Pointers, not copies: a copy's wide loads could not be forwarded from the crossings' just-made stores.
      const Crossing* ends[2];
      int found = 0;
      for (const auto& [i, j] : {std::pair{f[0], f[1]}, {f[0], f[2]}, {f[1], f[2]}})
        if (((above >> i) & 1) != ((above >> j) & 1)) ends[found++] = &edge[kEdgeIndex[i][j]];
      if (ends[1]->x < ends[0]->x) std::swap(ends[0], ends[1]);
      const Crossing& p = *ends[0];
      const Crossing& r = *ends[1];
      if (!(p.x < r.x)) continue;  // parallel to the rays: covers no pixel centre
      // Pixels i with p.x <= sample_x(i) < r.x, clipped to the image.
      const int i0 = first_sample_at_or_after(p.x), i1 = first_sample_at_or_after(r.x) - 1;
      if (i0 > i1) continue;
      const double per_x = 1.0 / (r.x - p.x);  // one division for both slopes
      segments.push_back({p.x, p.w, p.q, (r.w - p.w) * per_x, (r.q - p.q) * per_x, std::int32_t(a.tet), n, r.x, i0, i1,
                          slot, std::uint8_t(k)});
    }
  }
}

}  // namespace pvr::sweep_detail
