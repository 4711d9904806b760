#include <bit>
#include <cmath>
#include <cstring>

#include "pvr/core/error.hpp"
#include "pvr/core/knob_table.hpp"
#include "pvr/io/binary_data.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"

namespace pvr {
namespace {

std::uint32_t big_u32(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint32_t u;
  std::memcpy(&u, &b[at], 4);
  if constexpr (std::endian::native == std::endian::little) u = __builtin_bswap32(u);
  return u;
}

float big_f32(const std::vector<std::uint8_t>& b, std::size_t at) {
  const std::uint32_t u = big_u32(b, at);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

struct Dims {
  std::size_t ni, nj, nk;
  std::size_t count() const { return ni * nj * nk; }
};

Dims read_dims(const std::vector<std::uint8_t>& b, const std::string& path) {
  if (b.size() < 12)
    throw input_error_at_offset(path, 0, "truncated: a PLOT3D file starts with three int32 dimensions");
  const auto d = [&](std::size_t at) {
    const auto v = std::int32_t(big_u32(b, at));
    if (v < 2 || v > (1 << 20)) {
      throw input_error_at_offset(
          path, at,
          "dimension " + std::to_string(v) + " out of range 2..2^20 (is the file big-endian, 3-D, one grid?)");
    }
    return std::size_t(v);
  };
  Dims dims{d(0), d(4), d(8)};
  if (dims.count() > (std::size_t(1) << 31)) throw input_error_at_offset(path, 0, "the grid is too large");
  return dims;
}

void need(const std::vector<std::uint8_t>& b, std::size_t bytes, const std::string& path, const std::string& what) {
  if (b.size() < bytes) {
    throw input_error_at_offset(
        path, b.size(),
        "truncated: " + what + " needs " + std::to_string(bytes) + " bytes, the file has " + std::to_string(b.size()));
  }
}

// Grid lines 0, s, 2s, ... and the last one along an axis of n points.
std::vector<std::size_t> kept_lines(std::size_t n, std::size_t s) {
  std::vector<std::size_t> lines;
  for (std::size_t i = 0; i < n; i += s) lines.push_back(i);
  if (lines.back() != n - 1) lines.push_back(n - 1);
  return lines;
}

// Keeps the points on the kept grid lines, in the same i-fastest order.
Dims coarsen(TetMesh& m, std::vector<std::uint8_t>& blanked, const Dims& d, std::size_t s) {
  if (s == 1) return d;
  const auto li = kept_lines(d.ni, s), lj = kept_lines(d.nj, s), lk = kept_lines(d.nk, s);
  std::vector<glm::dvec3> positions;
  std::vector<double> scalars;
  std::vector<std::uint8_t> blank;
  for (std::size_t k : lk)
    for (std::size_t j : lj)
      for (std::size_t i : li) {
        const std::size_t at = i + d.ni * (j + d.nj * k);
        positions.push_back(m.positions[at]);
        scalars.push_back(m.scalars[at]);
        blank.push_back(blanked[at]);
      }
  m.positions.swap(positions);
  m.scalars.swap(scalars);
  blanked.swap(blank);
  return {li.size(), lj.size(), lk.size()};
}

}  // namespace

TetMesh read_plot3d(const std::string& xyz_path, const std::string& q_path, const std::string& field,
                    std::size_t* dropped, int stride) {
  if (stride < 1 || stride > 1 << 20)
    throw InputError("--stride: expected a positive integer, found " + std::to_string(stride));
  int field_index = -1;
  for (int i = 0; i < int(kPlot3dFields.size()); ++i)
    if (field == kPlot3dFields[std::size_t(i)]) field_index = i;
  if (field_index < 0) {
    throw InputError("--field '" + field + "': expected " +
                     cli_choice_list(std::vector<std::string>(kPlot3dFields.begin(), kPlot3dFields.end())));
  }
  const auto xyz = read_file_bytes(xyz_path);
  const Dims full = read_dims(xyz, xyz_path);
  const std::size_t n = full.count();
  need(xyz, 12 + 12 * n, xyz_path, "X, Y and Z");
  // IBLANK when a whole int32 array follows and it is not all zero (zeros are padding).
  std::vector<std::uint8_t> blanked(n, 0);
  if (xyz.size() >= 12 + 16 * n) {
    bool any = false;
    for (std::size_t i = 0; i < n && !any; ++i) any = big_u32(xyz, 12 + 12 * n + 4 * i) != 0;
    if (any)
      for (std::size_t i = 0; i < n; ++i) blanked[i] = big_u32(xyz, 12 + 12 * n + 4 * i) == 0;
  }
  const auto q = read_file_bytes(q_path);
  const Dims dq = read_dims(q, q_path);
  if (dq.ni != full.ni || dq.nj != full.nj || dq.nk != full.nk) {
    throw input_error_at_offset(q_path, 0,
                                "the Q grid is " + std::to_string(dq.ni) + "x" + std::to_string(dq.nj) + "x" +
                                    std::to_string(dq.nk) + ", the XYZ grid " + std::to_string(full.ni) + "x" +
                                    std::to_string(full.nj) + "x" + std::to_string(full.nk));
  }
  need(q, 28 + 20 * n, q_path, "the five Q arrays");
  TetMesh m;
  m.description = xyz_path + " + " + q_path + " (" + field + ")";
  m.positions.resize(n);
  m.scalars.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    m.positions[i] = {big_f32(xyz, 12 + 4 * i), big_f32(xyz, 12 + 4 * (n + i)), big_f32(xyz, 12 + 4 * (2 * n + i))};
    const auto qv = [&](int a) { return double(big_f32(q, 28 + 4 * (std::size_t(a) * n + i))); };
    const double rho = qv(0), mx = qv(1), my = qv(2), mz = qv(3), e = qv(4);
    const double m2 = mx * mx + my * my + mz * mz;
    double s = 0;
    switch (field_index) {
      case 0: s = rho; break;
      case 1: s = 0.4 * (e - 0.5 * m2 / rho); break;
      case 2: s = std::sqrt(m2) / rho; break;
      case 3: s = mx; break;
      case 4: s = my; break;
      case 5: s = mz; break;
      default: s = e; break;
    }
    if (!std::isfinite(s) && !blanked[i]) {
      throw input_error_at_offset(
          q_path, 28 + 4 * i,
          "point " + std::to_string(i) + ": the " + field + " is not finite (density " + std::to_string(rho) + ")");
    }
    m.scalars[i] = std::isfinite(s) ? s : 0.0;
  }
  const Dims d = coarsen(m, blanked, full, std::size_t(stride));
  if (stride > 1) m.description += ", every " + std::to_string(stride) + "th grid line";
  // Five tetrahedra per hexahedron; corner c = di + 2 dj + 4 dk. Even cells have
  // the central tetrahedron {0,3,5,6}, odd ones {1,2,4,7}: neighbours differ in
  // parity, so their shared faces are cut along the same diagonal.
  // Each listed positively oriented for a right-handed cell.
  static constexpr int kEven[5][4] = {{0, 3, 6, 5}, {1, 0, 5, 3}, {2, 0, 3, 6}, {4, 0, 6, 5}, {7, 3, 5, 6}};
  static constexpr int kOdd[5][4] = {{1, 2, 4, 7}, {0, 1, 2, 4}, {3, 1, 7, 2}, {5, 1, 4, 7}, {6, 2, 7, 4}};
  // The grid's handedness is the majority sign of its tetrahedra; those of the
  // other sign come from folded cells and would overlap their neighbours, and
  // those of no volume from collapsed ones: both are left out (and counted).
  std::vector<std::array<std::uint32_t, 4>> candidates;
  std::vector<double> volumes;
  std::size_t skipped = 0, positive = 0, negative = 0;
  const auto index = [&](std::size_t i, std::size_t j, std::size_t k) { return i + d.ni * (j + d.nj * k); };
  for (std::size_t k = 0; k + 1 < d.nk; ++k)
    for (std::size_t j = 0; j + 1 < d.nj; ++j)
      for (std::size_t i = 0; i + 1 < d.ni; ++i) {
        std::uint32_t c[8];
        bool blank = false;
        for (int v = 0; v < 8; ++v) {
          c[v] = std::uint32_t(index(i + (v & 1), j + ((v >> 1) & 1), k + ((v >> 2) & 1)));
          blank = blank || blanked[c[v]];
        }
        if (blank) continue;
        const auto& split = ((i + j + k) % 2 == 0) ? kEven : kOdd;
        for (const auto& t : split) {
          const std::array<std::uint32_t, 4> tet{c[t[0]], c[t[1]], c[t[2]], c[t[3]]};
          const glm::dvec3 a = m.positions[tet[0]], b = m.positions[tet[1]], cc = m.positions[tet[2]],
                           dd = m.positions[tet[3]];
          const double v6 = glm::dot(b - a, glm::cross(cc - a, dd - a));
          double longest = 0;
          for (const auto& [p, r] : {std::pair{a, b}, {a, cc}, {a, dd}, {b, cc}, {b, dd}, {cc, dd}})
            longest = std::max(longest, glm::length(r - p));
          if (!(std::abs(v6) > 1e-14 * longest * longest * longest)) {
            ++skipped;
            continue;
          }
          (v6 > 0 ? positive : negative) += 1;
          candidates.push_back(tet);
          volumes.push_back(v6);
        }
      }
  const bool left_handed = negative > positive;
  for (std::size_t t = 0; t < candidates.size(); ++t) {
    if ((volumes[t] < 0) != left_handed) {
      ++skipped;
      continue;
    }
    auto tet = candidates[t];
    if (left_handed) std::swap(tet[2], tet[3]);
    m.tets.push_back(tet);
  }
  m.dropped_tets = skipped;
  if (dropped) *dropped = skipped;
  finish_tet_mesh(m, m.description);
  return m;
}

}  // namespace pvr
