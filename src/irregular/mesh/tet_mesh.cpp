#include "pvr/irregular/mesh/tet_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "pvr/core/error.hpp"
#include "pvr/core/memory_limit.hpp"
#include "pvr/irregular/mesh/vertex_star.hpp"

namespace pvr {
namespace {

double six_volume(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  return glm::dot(b - a, glm::cross(c - a, d - a));
}

// The three vertices of face k (opposite vertex k), ordered so that they turn
// counter-clockwise seen from outside a positively oriented tetrahedron.
std::array<std::uint32_t, 3> face(const std::array<std::uint32_t, 4>& t, int k) {
  static constexpr int kFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  return {t[std::size_t(kFaces[k][0])], t[std::size_t(kFaces[k][1])], t[std::size_t(kFaces[k][2])]};
}

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Neighbours across faces. Each of the 4T faces is keyed by its sorted vertex
// triple; the keys are bucketed by their smallest vertex (a counting sort) and
// each small bucket sorted, so equal faces end up side by side: a run of one is
// a boundary face, of two a shared one. This replaced a hash map of vectors
// that allocated per face and took most of the load time.
void link_faces(TetMesh& m, const std::string& file) {
  struct FaceKey {
    std::uint32_t middle, largest, slot;  // slot = 4 * tetrahedron + face
    bool operator<(const FaceKey& o) const {
      return middle != o.middle ? middle < o.middle : largest != o.largest ? largest < o.largest : slot < o.slot;
    }
    bool same_face(const FaceKey& o) const { return middle == o.middle && largest == o.largest; }
  };
  const std::size_t slots = m.tets.size() * 4;
  const auto sorted_face = [&](std::size_t slot) {
    std::array<std::uint32_t, 3> f = face(m.tets[slot / 4], int(slot % 4));
    std::sort(f.begin(), f.end());
    return f;
  };
  std::vector<std::uint32_t> bucket_start(m.positions.size() + 1, 0);
  for (std::size_t s = 0; s < slots; ++s) ++bucket_start[sorted_face(s)[0] + 1];
  for (std::size_t v = 0; v < m.positions.size(); ++v) bucket_start[v + 1] += bucket_start[v];
  std::vector<FaceKey> keys(slots);
  {
    std::vector<std::uint32_t> fill(bucket_start.begin(), bucket_start.end() - 1);
    for (std::size_t s = 0; s < slots; ++s) {
      const auto f = sorted_face(s);
      keys[fill[f[0]]++] = {f[1], f[2], std::uint32_t(s)};
    }
  }
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::ptrdiff_t v = 0; v < std::ptrdiff_t(m.positions.size()); ++v) {
    std::sort(keys.begin() + bucket_start[std::size_t(v)], keys.begin() + bucket_start[std::size_t(v) + 1]);
  }
  m.neighbours.assign(m.tets.size(), {-1, -1, -1, -1});
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const std::size_t end = bucket_start[v + 1];
    for (std::size_t i = bucket_start[v]; i < end;) {
      std::size_t run = 1;
      while (i + run < end && keys[i + run].same_face(keys[i])) ++run;
      if (run >= 2) {
        const std::uint32_t a = keys[i].slot, b = keys[i + 1].slot;
        const std::array<std::uint32_t, 3> fa = face(m.tets[a / 4], int(a % 4)), fb = face(m.tets[b / 4], int(b % 4));
        // Seen from outside each tetrahedron, a shared face turns opposite ways.
        const bool opposite = (fa[0] == fb[0] && fa[1] == fb[2] && fa[2] == fb[1]) ||
                              (fa[0] == fb[1] && fa[1] == fb[0] && fa[2] == fb[2]) ||
                              (fa[0] == fb[2] && fa[1] == fb[1] && fa[2] == fb[0]);
        if (!opposite) {
          throw input_error(file, "tetrahedra " + std::to_string(a / 4) + " and " + std::to_string(b / 4) +
                                      " overlap: they lie on the same side of their shared face");
        }
        if (run > 2) {
          const std::uint32_t c = keys[i + 2].slot;
          const std::array<std::uint32_t, 3> fc = face(m.tets[c / 4], int(c % 4));
          throw input_error(file, "face (" + std::to_string(fc[0]) + " " + std::to_string(fc[1]) + " " +
                                      std::to_string(fc[2]) + ") is shared by more than two tetrahedra (" +
                                      std::to_string(a / 4) + ", " + std::to_string(c / 4) +
                                      ", ...): the mesh is not manifold");
        }
        m.neighbours[a / 4][a % 4] = std::int32_t(b / 4);
        m.neighbours[b / 4][b % 4] = std::int32_t(a / 4);
      }
      i += run;
    }
  }
}

// The external vertices with a tetrahedron of each, and the fans of pinched
// vertices: each vertex's incident tetrahedra, counted then listed (compressed
// rows, dropped afterwards), against what the walk from the first one reaches.
void find_fans(TetMesh& m, const std::vector<std::uint8_t>& vertex_external) {
  std::vector<std::uint32_t> offsets(m.positions.size() + 1, 0);
  for (const auto& tet : m.tets)
    for (std::uint32_t v : tet) ++offsets[v + 1];
  for (std::size_t v = 0; v < m.positions.size(); ++v) offsets[v + 1] += offsets[v];
  std::vector<std::uint32_t> incident(m.tets.size() * 4);
  {
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::uint32_t t = 0; t < m.tets.size(); ++t)
      for (std::uint32_t v : m.tets[t]) incident[fill[v]++] = t;
  }
  m.external_vertices.clear();
  m.external_vertex_tets.clear();
  m.pinched_fans.clear();
  VertexStar star;
  for (std::uint32_t v = 0; v < m.positions.size(); ++v) {
    if (offsets[v] == offsets[v + 1]) continue;  // in no tetrahedron
    if (vertex_external[v]) {
      m.external_vertices.push_back(v);
      m.external_vertex_tets.push_back(incident[offsets[v]]);
    }
    star.clear();
    star.add_fan(m, v, incident[offsets[v]]);
    if (star.tets().size() == offsets[v + 1] - offsets[v]) continue;
    m.pinched_fans.emplace_back(v, incident[offsets[v]]);  // every fan: a walk may start in any of them
    for (std::uint32_t o = offsets[v] + 1; o < offsets[v + 1]; ++o) {
      if (star.contains(incident[o])) continue;
      m.pinched_fans.emplace_back(v, incident[o]);
      star.add_fan(m, v, incident[o]);
    }
  }
}

}  // namespace

std::size_t TetMesh::bytes() const {
  return positions.size() * sizeof(glm::dvec3) + scalars.size() * sizeof(double) +
         tets.size() * sizeof(std::array<std::uint32_t, 4>) + neighbours.size() * sizeof(std::array<std::int32_t, 4>) +
         (external_vertices.size() + external_vertex_tets.size()) * sizeof(std::uint32_t) +
         pinched_fans.size() * sizeof(pinched_fans[0]);
}

void finish_tet_mesh(TetMesh& m, const std::string& file) {
  // The topology's arrays and the face keys (about 100 bytes a tetrahedron at its peak,
  // 41 a vertex) come on top of what the reader holds: refuse what cannot fit first.
  require_memory(double(m.tets.size()) * 100.0 + double(m.positions.size()) * 41.0,
                 file + ": " + std::to_string(m.tets.size()) + " tetrahedra");
  if (m.scalars.size() != m.positions.size()) {
    throw input_error(
        file, std::to_string(m.positions.size()) + " vertices but " + std::to_string(m.scalars.size()) + " scalars");
  }
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const glm::dvec3 p = m.positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(m.scalars[i])) {
      throw input_error(file, "vertex " + std::to_string(i) + " has a non-finite coordinate or scalar");
    }
  }
  m.repaired_orientations = 0;
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    auto& tet = m.tets[t];
    for (std::uint32_t v : tet) {
      if (v >= m.positions.size()) {
        throw input_error(file, "tetrahedron " + std::to_string(t) + " uses vertex " + std::to_string(v) + " of " +
                                    std::to_string(m.positions.size()));
      }
    }
    const glm::dvec3 a = m.positions[tet[0]], b = m.positions[tet[1]], c = m.positions[tet[2]], d = m.positions[tet[3]];
    double longest = 0;
    for (const auto& [p, q] : {std::pair{a, b}, {a, c}, {a, d}, {b, c}, {b, d}, {c, d}})
      longest = std::max(longest, glm::length(q - p));
    const double v6 = six_volume(a, b, c, d);
    if (!(std::abs(v6) > 1e-14 * longest * longest * longest)) {
      throw input_error(file, "tetrahedron " + std::to_string(t) + " (" + std::to_string(tet[0]) + " " +
                                  std::to_string(tet[1]) + " " + std::to_string(tet[2]) + " " + std::to_string(tet[3]) +
                                  ") has zero volume");
    }
    if (v6 < 0) {
      std::swap(tet[2], tet[3]);
      ++m.repaired_orientations;
    }
  }
  link_faces(m, file);
  std::vector<std::uint8_t> vertex_external(m.positions.size(), 0);
  m.external_faces = 0;
  for (std::uint32_t t = 0; t < m.tets.size(); ++t)
    for (int k = 0; k < 4; ++k)
      if (m.neighbours[t][std::size_t(k)] < 0) {
        ++m.external_faces;
        for (std::uint32_t v : face(m.tets[t], k)) vertex_external[v] = 1;
      }
  find_fans(m, vertex_external);
  // Connected components through shared faces.
  std::vector<std::uint32_t> parent(m.tets.size());
  std::iota(parent.begin(), parent.end(), 0u);
  for (std::uint32_t t = 0; t < m.tets.size(); ++t)
    for (std::int32_t n : m.neighbours[t])
      if (n >= 0) parent[find_root(parent, t)] = find_root(parent, std::uint32_t(n));
  // Only their number is kept: nothing asks which component a tetrahedron is in.
  m.components = 0;
  for (std::uint32_t t = 0; t < m.tets.size(); ++t) m.components += find_root(parent, t) == t;
  if (!m.positions.empty()) {
    m.lo = m.hi = m.positions[0];
    for (const auto& p : m.positions) m.lo = glm::min(m.lo, p), m.hi = glm::max(m.hi, p);
    const auto [smin, smax] = std::minmax_element(m.scalars.begin(), m.scalars.end());
    m.scalar_min = *smin, m.scalar_max = *smax;
  }
}

}  // namespace pvr

namespace pvr {
namespace {

// Eight bytes at a time, each word mixed in (splitmix64's finaliser): fast on
// hundreds of megabytes, and every bit of every word reaches the hash.
std::uint64_t hash_words(const void* data, std::size_t bytes, std::uint64_t h) {
  const auto mix = [](std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
  };
  const auto* p = static_cast<const unsigned char*>(data);
  std::size_t i = 0;
  for (; i + 8 <= bytes; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    h = mix(h ^ w);
  }
  std::uint64_t tail = 0;
  std::memcpy(&tail, p + i, bytes - i);
  return mix(h ^ tail ^ (std::uint64_t(bytes) << 56));
}

}  // namespace

MeshTopologyKey topology_key(const TetMesh& mesh) {
  std::uint64_t h = hash_words(mesh.tets.data(), mesh.tets.size() * sizeof(mesh.tets[0]), 0x5eed);
  h = hash_words(mesh.positions.data(), mesh.positions.size() * sizeof(glm::dvec3), h);
  return {mesh.positions.size(), mesh.tets.size(), h};
}

}  // namespace pvr
