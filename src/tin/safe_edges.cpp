#include "safe_edges.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pvr::tin_detail {
namespace {

constexpr int kPrimitiveCell = 8;                           // grid points a side of a cell of the primitive-edge mask
constexpr int kSafeDepth = 4096;                            // safe(): long primitive edges shrink one step a level
constexpr std::size_t kMemoEntries = std::size_t(1) << 20;  // then the memo starts afresh

}  // namespace

SafeEdges::SafeEdges(const HeightField& dem, const VerticalError& error,
                     const std::vector<std::array<int, 4>>& primitive_boxes)
    : h_(dem), error_(error), any_primitive_(!primitive_boxes.empty()) {
  mark_primitive_cells(primitive_boxes);
}

bool SafeEdges::safe(P u, P w, int depth) const {
  const P d = w - u;
  if (std::max(std::abs(d.x), std::abs(d.y)) <= 1 && d != P(1, -1) && d != P(-1, 1)) return true;
  const std::uint64_t key = (std::uint64_t(std::uint32_t(u.x)) * 73856093u) ^
                            (std::uint64_t(std::uint32_t(u.y)) << 20) ^ (std::uint64_t(std::uint32_t(w.x)) << 40) ^
                            (std::uint64_t(std::uint32_t(w.y)) * 19349663u);
  if (const auto it = memo_.find(key); it != memo_.end() && it->second.first == u && it->second.second.first == w) {
    return it->second.second.second;
  }
  bool result = false;
  if (depth < kSafeDepth) {
    const auto valid = [&](P q) { return !error_.has_nodata() || h_.is_valid(q.x, q.y); };
    const auto fits_along = [&](P a, P b) { return error_.edge(a, b) <= error_.limit(); };
    result = for_each_thin_apex(h_, u, w, 1, [&](P q) {
      return valid(q) && fits_along(u, q) && fits_along(q, w) && safe(u, q, depth + 1) && safe(q, w, depth + 1);
    });
  }
  if (memo_.size() > kMemoEntries) memo_.clear();
  memo_[key] = {u, {w, result}};
  return result;
}

bool SafeEdges::must_be_primitive(P u, P w) const {
  if (std::gcd(std::abs(w.x - u.x), std::abs(w.y - u.y)) <= 1) return false;
  const P lo = glm::min(u, w) / kPrimitiveCell, hi = glm::max(u, w) / kPrimitiveCell;
  for (int y = lo.y; y <= hi.y; ++y)
    for (int x = lo.x; x <= hi.x; ++x)
      if (primitive_cells_[std::size_t(y) * std::size_t(primitive_cells_x_) + std::size_t(x)]) return true;
  return false;
}

void SafeEdges::mark_primitive_cells(const std::vector<std::array<int, 4>>& boxes) {
  if (boxes.empty()) return;
  primitive_cells_x_ = h_.width / kPrimitiveCell + 1;
  const int cells_y = h_.height / kPrimitiveCell + 1;
  primitive_cells_.assign(std::size_t(primitive_cells_x_) * std::size_t(cells_y), 0);
  for (const auto& b : boxes)
    for (int y = std::max(0, b[1] / kPrimitiveCell); y <= std::min(cells_y - 1, b[3] / kPrimitiveCell); ++y)
      for (int x = std::max(0, b[0] / kPrimitiveCell); x <= std::min(primitive_cells_x_ - 1, b[2] / kPrimitiveCell);
           ++x)
        primitive_cells_[std::size_t(y) * std::size_t(primitive_cells_x_) + std::size_t(x)] = 1;
}

}  // namespace pvr::tin_detail
