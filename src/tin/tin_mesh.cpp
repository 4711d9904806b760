#include "tin_mesh.hpp"

#include <algorithm>
#include <tuple>

#include "pvr/core/error.hpp"

namespace pvr::tin_detail {

namespace {

// Interleaved bits of (x, y): the Z-order curve's index of a grid point.
std::uint64_t z_order(P p) {
  const auto spread = [](std::uint64_t v) {
    v &= 0xffffffffu;
    v = (v | (v << 16)) & 0x0000ffff0000ffffull;
    v = (v | (v << 8)) & 0x00ff00ff00ff00ffull;
    v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0full;
    v = (v | (v << 2)) & 0x3333333333333333ull;
    return (v | (v << 1)) & 0x5555555555555555ull;
  };
  return spread(std::uint32_t(p.x)) | (spread(std::uint32_t(p.y)) << 1);
}

}  // namespace

void TinMesh::link() {
  // Triangles in the Z-order of their centroids, vertices in their own.
  std::sort(pending_.begin(), pending_.end(), [](const auto& s, const auto& t) {
    return z_order((s[0] + s[1] + s[2]) / 3) < z_order((t[0] + t[1] + t[2]) / 3);
  });
  std::vector<std::pair<std::uint64_t, std::uint32_t>> corners;  // (z-order, 3 * triangle + corner)
  corners.reserve(3 * pending_.size());
  for (std::size_t t = 0; t < pending_.size(); ++t)
    for (int k = 0; k < 3; ++k) corners.emplace_back(z_order(pending_[t][k]), std::uint32_t(3 * t + k));
  std::sort(corners.begin(), corners.end());
  corners_.assign(pending_.size(), {kNone, kNone, kNone});
  across_.assign(pending_.size(), {kNone, kNone, kNone});
  for (std::size_t k = 0; k < corners.size(); ++k) {
    if (k == 0 || corners[k].first != corners[k - 1].first) {
      position_.push_back(pending_[corners[k].second / 3][corners[k].second % 3]);
      triangles_at_.push_back(0);
      some_triangle_.push_back(int(corners[k].second / 3));
    }
    corners_[corners[k].second / 3][corners[k].second % 3] = int(position_.size()) - 1;
    ++triangles_at_.back();
  }
  live_ = pending_.size();
  pending_ = {};
  corners = {};
  // Half-edges sorted by their undirected edge: the two sides of an inner edge meet.
  std::vector<std::tuple<int, int, int>> half_edges;
  half_edges.reserve(3 * corners_.size());
  for (std::size_t t = 0; t < corners_.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      const int a = corners_[t][i], b = corners_[t][(i + 1) % 3];
      half_edges.emplace_back(std::min(a, b), std::max(a, b), int(3 * t + i));
    }
  std::sort(half_edges.begin(), half_edges.end());
  for (std::size_t k = 0; k < half_edges.size();) {
    std::size_t e = k + 1;
    while (e < half_edges.size() && std::get<0>(half_edges[e]) == std::get<0>(half_edges[k]) &&
           std::get<1>(half_edges[e]) == std::get<1>(half_edges[k]))
      ++e;
    PVR_CHECK(e - k <= 2, "TIN mesh: an edge is shared by more than two triangles");
    if (e - k == 2) {
      const int h = std::get<2>(half_edges[k]), g = std::get<2>(half_edges[k + 1]);
      PVR_CHECK(corners_[h / 3][h % 3] != corners_[g / 3][g % 3], "TIN mesh: two neighbours run an edge the same way");
      set_across(h / 3, h % 3, g);
    }
    k = e;
  }
}

Tin TinMesh::to_tin() const {
  Tin tin;
  std::vector<int> number(position_.size(), kNone);
  tin.triangles.reserve(live_);
  for (std::size_t t = 0; t < corners_.size(); ++t) {
    if (!alive(int(t))) continue;
    std::array<std::uint32_t, 3> out{};
    for (int k = 0; k < 3; ++k) {
      int& n = number[corners_[t][k]];
      if (n == kNone) {
        n = int(tin.vertices.size());
        tin.vertices.push_back(position_[corners_[t][k]]);
      }
      out[k] = std::uint32_t(n);
    }
    tin.triangles.push_back(out);
  }
  return tin;
}

bool TinMesh::star(int v, Star& out) const {
  out.triangles.clear();
  out.link.clear();
  out.outside.clear();
  const int count = triangles_at_[v];
  if (count == 0) return false;
  const auto corner_of = [&](int t) {
    for (int i = 0; i < 3; ++i)
      if (corners_[t][i] == v) return i;
    return kNone;
  };
  // Clockwise to the fan's first triangle (across v -> corner i+1), or all round.
  int t = some_triangle_[v], i = corner_of(t);
  PVR_CHECK(i != kNone, "TIN mesh: a vertex's triangle does not hold it");
  out.boundary = false;
  for (int steps = 0;; ++steps) {
    if (steps > count) return false;
    const int h = across_[t][i];
    if (h == kNone) {
      out.boundary = true;
      break;
    }
    t = h / 3;
    i = (h % 3 + 1) % 3;
    if (t == some_triangle_[v]) break;
  }
  // Counter-clockwise round the fan.
  const int first = t;
  for (;;) {
    out.triangles.push_back(t);
    out.link.push_back(corners_[t][(i + 1) % 3]);
    out.outside.push_back(across_[t][(i + 1) % 3]);
    if (int(out.triangles.size()) > count) return false;
    const int h = across_[t][(i + 2) % 3];
    if (h == kNone) {
      if (!out.boundary) return false;
      out.link.push_back(corners_[t][(i + 2) % 3]);
      out.outside.push_back(kNone);  // the closing edge becomes the boundary
      break;
    }
    t = h / 3;
    i = h % 3;
    if (t == first) break;
  }
  return int(out.triangles.size()) == count;
}

int TinMesh::new_slot() {
  ++live_;
  if (!free_slots_.empty()) {
    const int t = free_slots_.back();
    free_slots_.pop_back();
    return t;
  }
  corners_.push_back({kNone, kNone, kNone});
  across_.push_back({kNone, kNone, kNone});
  return int(corners_.size()) - 1;
}

void TinMesh::free_slot(int t) {
  for (int k = 0; k < 3; ++k) --triangles_at_[corners_[t][k]];
  corners_[t] = {kNone, kNone, kNone};
  across_[t] = {kNone, kNone, kNone};
  free_slots_.push_back(t);
  --live_;
}

void TinMesh::set_across(int t, int i, int half_edge) {
  across_[t][i] = half_edge;
  if (half_edge != kNone) across_[half_edge / 3][half_edge % 3] = 3 * t + i;
}

std::vector<int> TinMesh::replace_star(const Star& star, const std::vector<std::array<int, 3>>& triangles) {
  for (int t : star.triangles) free_slot(t);
  const int n = int(star.link.size());
  std::vector<int> slots;
  slots.reserve(triangles.size());
  for (const auto& local : triangles) {
    const int t = new_slot();
    slots.push_back(t);
    for (int k = 0; k < 3; ++k) {
      corners_[t][k] = star.link[local[k]];
      ++triangles_at_[corners_[t][k]];
      some_triangle_[corners_[t][k]] = t;
    }
  }
  for (std::size_t a = 0; a < triangles.size(); ++a)
    for (int k = 0; k < 3; ++k) {
      const int p = triangles[a][k], q = triangles[a][(k + 1) % 3];
      if (q == (p + 1) % n) {
        set_across(slots[a], k, star.outside[p]);
        continue;
      }
      for (std::size_t b = a + 1; b < triangles.size(); ++b)
        for (int m = 0; m < 3; ++m)
          if (triangles[b][m] == q && triangles[b][(m + 1) % 3] == p) set_across(slots[a], k, 3 * slots[b] + m);
    }
  return slots;
}

std::array<int, 2> TinMesh::flip(int t, int i) {
  const int h = across_[t][i];
  PVR_CHECK(h != kNone, "TIN mesh: a boundary edge cannot be flipped");
  const int u = h / 3, j = h % 3;
  const int a = corners_[t][i], b = corners_[t][(i + 1) % 3], c = corners_[t][(i + 2) % 3];
  const int d = corners_[u][(j + 2) % 3];
  const int tbc = across_[t][(i + 1) % 3], tca = across_[t][(i + 2) % 3];
  const int uad = across_[u][(j + 1) % 3], udb = across_[u][(j + 2) % 3];
  corners_[t] = {a, d, c};
  corners_[u] = {d, b, c};
  set_across(t, 0, uad);
  set_across(t, 1, 3 * u + 2);
  set_across(t, 2, tca);
  set_across(u, 0, udb);
  set_across(u, 1, tbc);
  --triangles_at_[a], --triangles_at_[b], ++triangles_at_[c], ++triangles_at_[d];
  some_triangle_[a] = t, some_triangle_[b] = u, some_triangle_[c] = t, some_triangle_[d] = t;
  return {t, u};
}

std::size_t TinMesh::memory_bytes() const {
  return position_.capacity() * sizeof(P) + (corners_.capacity() + across_.capacity()) * sizeof(std::array<int, 3>) +
         (triangles_at_.capacity() + some_triangle_.capacity() + free_slots_.capacity()) * sizeof(int);
}

}  // namespace pvr::tin_detail
