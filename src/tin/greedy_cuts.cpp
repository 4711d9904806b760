#include "pvr/tin/greedy_cuts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

#include "domain_polygons.hpp"
#include "grid_predicates.hpp"
#include "polygon_schedule.hpp"
#include "polygon_set.hpp"
#include "pvr/core/error.hpp"
#include "safe_edges.hpp"
#include "vertical_error.hpp"

namespace pvr {
namespace {

using tin_detail::Box;
using tin_detail::P;
using namespace tin_detail;  // the grid predicates
using tin_detail::PolygonSet;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr int kBiteRetries = 2;
constexpr std::size_t kStrongPasses = 8;  // counting passes at most under strong feasibility
// Ears and greedy bites keep their smallest angle above ~5.7 degrees (sin 0.1):
// measured on the shared DEMs, 5-15% fewer triangles than with none.
constexpr double kMinSine = 0.1;

// What Greedy-Cuts learnt of a polygon node's failed tests, by node number
// (positions, so recycling is safe): the ear (prev, this, next) and the bites on
// the edge (this, next).
struct NodeMemo {
  P ear_tested_prev{-1, -1}, ear_tested_next{-1, -1}, bite_tested_next{-1, -1};
  std::uint32_t bite_infeasible = 0;  // bit k: the k-th candidate apex of that edge does not fit
  bool bite_exhausted = false;        // every candidate does not fit: never try the edge again
  std::uint8_t bite_retries = 0;      // times retried because an apex was blocked
  P split_failed_next{-1, -1};        // edge splitting found nothing that fits on (this, next)
  P thin_failed_next{-1, -1};         // nor did the thin bites
};

class Simplifier {
 public:
  Simplifier(const HeightField& dem, const GreedyCutsOptions& o, const TriangleSink& emit)
      : h_(dem),
        error_(dem, o.epsilon, o.feasibility == Feasibility::Strong),
        bite_reach_(o.bite_reach),
        strong_(o.feasibility == Feasibility::Strong),
        safe_(dem, error_, o.primitive_edge_boxes),
        emit_(emit),
        polys_(dem.width, dem.height) {
    polys_.set_listener({[this](int v) {
                           if (std::size_t(v) >= memo_.size()) memo_.resize(std::size_t(v) + 1);
                           memo_[std::size_t(v)] = NodeMemo{};
                         },
                         [this](int from, int to) {
                           // The edge keeps what was learnt about it; `from` has a new edge.
                           NodeMemo& f = memo_[std::size_t(from)];
                           NodeMemo& t = memo_[std::size_t(to)];
                           t.bite_tested_next = f.bite_tested_next;
                           t.bite_infeasible = f.bite_infeasible;
                           t.bite_exhausted = f.bite_exhausted;
                           t.bite_retries = f.bite_retries;
                           t.split_failed_next = f.split_failed_next;
                           t.thin_failed_next = f.thin_failed_next;
                           f.bite_tested_next = P(-1, -1);
                         }});
    const tin_detail::DomainPlan plan = tin_detail::plan_domain(dem, o.features, [this](P a, P b, int sides) {
      // Under strong feasibility a kept edge must also be closable from the domain's side(s).
      return error_.segment(a, b) <= error_.limit() &&
             (!strong_ || ((!(sides & 1) || safe_.safe(a, b)) && (!(sides & 2) || safe_.safe(b, a))));
    });
    constraint_edges_ = plan.constraint_edges;
    constraint_points_ = plan.constraint_points;
    stats_.cut_columns = plan.cut_columns.size();
    for (const auto& loop : plan.loops) schedule_.add_polygon(polys_.add_polygon(loop));
  }

  GreedyCutsStats run() {
    schedule_.run(*this);
    stats_.peak_polygon_vertices = polys_.peak_nodes();
    stats_.peak_polygon_bytes =
        polys_.peak_bytes() + polys_.peak_nodes() * sizeof(NodeMemo) + schedule_.peak_entries() * sizeof(int);
    return stats_;
  }

 private:
  friend class tin_detail::PolygonSchedule;  // calls try_ear, try_bite and unstick
  bool alive(int v) const { return v >= 0 && polys_[v].alive; }

  // Section 6.3.2: a triangle may not hold a point feature except as a vertex,
  // nor cross an edge feature.
  bool respects_features(P a, P b, P c) const {
    if (constraint_points_.empty()) return true;
    const Box box = box_of(a, b, c);
    for (P q : constraint_points_) {
      if (q.x < box.lo.x || q.x > box.hi.x || q.y < box.lo.y || q.y > box.hi.y || q == a || q == b || q == c) continue;
      if (in_closed_triangle(a, b, c, q)) return false;
    }
    for (const auto& [u, w] : constraint_edges_) {
      if (std::max(u.x, w.x) < box.lo.x || std::min(u.x, w.x) > box.hi.x || std::max(u.y, w.y) < box.lo.y ||
          std::min(u.y, w.y) > box.hi.y) {
        continue;
      }
      if (segments_cross_properly(a, b, u, w) || segments_cross_properly(b, c, u, w) ||
          segments_cross_properly(c, a, u, w)) {
        return false;
      }
    }
    return true;
  }

  // Slivers cost triangles later (their long edges cut the terrain badly): ear
  // cutting and greedy biting leave them to the operations of last resort.
  static bool well_shaped(P a, P b, P c) {
    const double twice_area = double(cross(a, b, c));
    double l[3] = {glm::length(glm::dvec2(b - a)), glm::length(glm::dvec2(c - b)), glm::length(glm::dvec2(a - c))};
    std::sort(l, l + 3);
    return twice_area / (l[1] * l[2]) >= kMinSine;  // the sine of the smallest angle
  }

  bool feasible(P a, P b, P c) const {
    return respects_features(a, b, c) && error_.triangle(a, b, c) <= error_.limit();
  }

  // feasible(), and under strong feasibility each new polygon edge safe:
  // `open_bc`/`open_ca` say that edge b-c / c-a of the triangle stays on a polygon.
  bool fits(P a, P b, P c, bool open_bc, bool open_ca) const {
    if (!feasible(a, b, c)) return false;
    if (!strong_) return true;
    if (safe_.any_primitive() &&
        ((open_bc && safe_.must_be_primitive(b, c)) || (open_ca && safe_.must_be_primitive(c, a)))) {
      return false;
    }
    return (!open_bc || safe_.safe(c, b)) && (!open_ca || safe_.safe(a, c));
  }

  void output(P a, P b, P c) {
    emit_(a, b, c);
    ++stats_.triangles;
  }

  // Triangle (a, b = next(a), p) lies inside a's polygon: no other vertex in the
  // closed triangle and no edge touching the new edges b-p, p-a away from their
  // shared corners. Then nothing of the boundary enters the triangle, whose side
  // along a-b is inside, so all of it is (p included).
  bool valid_bite(int a_node, P p, int p_node) {
    const int b_node = polys_.next(a_node);
    const P a = polys_.at(a_node), b = polys_.at(b_node);
    if (orientation(a, b, p) <= 0) return false;
    bool ok = true;
    polys_.for_each_edge_near(box_of(a, b, p), polys_[a_node].polygon, [&](int k) {
      if (!ok) return;
      const int l = polys_.next(k);
      const P pk = polys_.at(k), pl = polys_.at(l);
      if (k != a_node && k != b_node && k != p_node && in_closed_triangle(a, b, p, pk)) ok = false;
      if (!ok || k == a_node) return;  // the edge a-b itself
      const bool at_a = k == a_node || l == a_node, at_b = k == b_node || l == b_node;
      if ((p_node >= 0 && (k == p_node || l == p_node))) return;
      if (!at_b && segments_touch(b, p, pk, pl)) ok = false;
      if (!at_a && segments_touch(p, a, pk, pl)) ok = false;
    });
    return ok;
  }

  bool try_ear(int v) {
    if (!alive(v)) return false;
    const PolygonSet::Node& n = polys_[v];
    NodeMemo& memo = memo_[std::size_t(v)];
    const int x = n.prev, y = n.next;
    const P a = polys_.at(x), tip = n.p, b = polys_.at(y);
    if (memo.ear_tested_prev == a && memo.ear_tested_next == b) return false;
    memo.ear_tested_prev = a, memo.ear_tested_next = b;
    if (orientation(a, tip, b) <= 0) return false;
    const bool last = polys_.next(y) == x;
    if (!last) {
      bool empty = true;
      polys_.for_each_edge_near(box_of(a, tip, b), n.polygon, [&](int k) {
        if (empty && k != x && k != v && k != y && in_closed_triangle(a, tip, b, polys_.at(k))) empty = false;
      });
      if (!empty) return false;
    }
    if (!well_shaped(a, tip, b) || !fits(tip, b, a, !last, false)) return false;  // the edge b-a stays
    output(a, tip, b);
    ++stats_.ears;
    polys_.remove(v);
    if (!last) {
      schedule_.queue_ear(x), schedule_.queue_ear(y), schedule_.queue_bite(x);
    }
    return true;
  }

  // Greedy biting on edge (v, next(v)): along its inward perpendicular through
  // the midpoint, from distance reach * |e|, halving (the dissertation starts at |e|).
  bool try_bite(int v) {
    if (!alive(v)) return false;
    const PolygonSet::Node& n = polys_[v];
    NodeMemo& memo = memo_[std::size_t(v)];
    const int b_node = n.next;
    const P a = n.p, b = polys_.at(b_node);
    if (memo.bite_tested_next != b) {
      memo.bite_tested_next = b, memo.bite_infeasible = 0, memo.bite_exhausted = false, memo.bite_retries = 0;
    } else if (memo.bite_exhausted) {
      return false;
    }
    const glm::dvec2 e(b - a), mid = (glm::dvec2(a) + glm::dvec2(b)) * 0.5;
    const double len = glm::length(e);
    const glm::dvec2 normal(-e.y / len, e.x / len);  // towards the interior (left of a -> b)
    bool blocked = false;
    P previous(-1, -1);
    int k = 0;
    for (double d = len * bite_reach_; d >= 0.5 && k < 32; d *= 0.5, ++k) {
      if (memo_[std::size_t(v)].bite_infeasible & (1u << k)) continue;
      const glm::dvec2 c = mid + normal * d;
      const P p(int(std::lround(c.x)), int(std::lround(c.y)));
      if (p == previous || p.x < 0 || p.y < 0 || p.x >= h_.width || p.y >= h_.height) {
        memo_[std::size_t(v)].bite_infeasible |= 1u << k;
        continue;
      }
      previous = p;
      const int ip = polys_.node_at(polys_[v].polygon, p);
      if (ip == v || ip == b_node) {  // an end of the edge itself: no triangle, ever
        memo_[std::size_t(v)].bite_infeasible |= 1u << k;
        continue;
      }
      if (!valid_bite(v, p, ip)) {
        blocked = true;
        continue;
      }
      if (!well_shaped(a, b, p) || !feasible(a, b, p)) {
        memo_[std::size_t(v)].bite_infeasible |= 1u << k;
        continue;
      }
      if (!fits(a, b, p, ip < 0 || ip != polys_.next(b_node), ip < 0 || ip != polys_.prev(v))) {
        memo_[std::size_t(v)].bite_infeasible |= 1u << k;
        continue;
      }
      ++stats_.bites;
      bite(v, p, ip);
      return true;
    }
    // A blocked apex may clear as the polygon shrinks: retried a few times, when
    // nothing else is left (more costs time quadratic in the boundary for little gain).
    if (blocked && memo_[std::size_t(v)].bite_retries < kBiteRetries) {
      ++memo_[std::size_t(v)].bite_retries;
      schedule_.queue_retry(v);
    } else if (!blocked) {
      memo_[std::size_t(v)].bite_exhausted = true;
    }
    return false;
  }

  // Takes triangle (a, next(a), p): p a vertex splits the polygon; otherwise p
  // joins it, and the edge nearest p may close a second triangle on it (split).
  void bite(int a, P p, int ip) {
    const int b = polys_.next(a);
    output(polys_.at(a), polys_.at(b), p);
    if (ip >= 0) {
      const int old_id = polys_[a].polygon;
      const int q = polys_.split(a, ip);
      ++stats_.splits;
      schedule_.queue_ear(a), schedule_.queue_ear(b), schedule_.queue_ear(ip), schedule_.queue_ear(q),
          schedule_.queue_bite(a), schedule_.queue_bite(ip);
      schedule_.schedule_pieces(old_id, {a, b, ip, q});
      return;
    }
    const int u = polys_.insert_after(a, p);
    schedule_.queue_ear(a), schedule_.queue_ear(u), schedule_.queue_ear(b), schedule_.queue_bite(a),
        schedule_.queue_bite(u);
    split_at_nearest_edge(u);
  }

  void split_at_nearest_edge(int u) {
    const P p = polys_.at(u);
    const int polygon = polys_[u].polygon;
    int best = -1;
    double best_distance = kInfinity;
    for (int r = 8; r <= 8 * 16 && best < 0; r *= 2) {
      polys_.for_each_edge_near({p - P(r), p + P(r)}, polygon, [&](int j) {
        const int l = polys_.next(j);
        if (j == u || l == u) return;
        const glm::dvec2 s(polys_.at(j)), t(polys_.at(l)), q(p);
        const double f = std::clamp(glm::dot(q - s, t - s) / glm::dot(t - s, t - s), 0.0, 1.0);
        const double d = glm::length(s + (t - s) * f - q);
        if (d < best_distance) best_distance = d, best = j;
      });
      if (best_distance > r) best = -1;  // a nearer edge may lie outside the box
    }
    if (best < 0) return;
    const int l = polys_.next(best);
    if (!valid_bite(best, p, u) || !fits(polys_.at(best), polys_.at(l), p, u != polys_.next(l), u != polys_.prev(best)))
      return;
    output(polys_.at(best), polys_.at(l), p);
    const int old_id = polys_[best].polygon;
    const int q = polys_.split(best, u);
    ++stats_.splits;
    schedule_.queue_ear(best), schedule_.queue_ear(l), schedule_.queue_ear(u), schedule_.queue_ear(q),
        schedule_.queue_bite(best), schedule_.queue_bite(u);
    schedule_.schedule_pieces(old_id, {best, l, u, q});
  }

  std::vector<int> nodes_of(int head) const {
    std::vector<int> nodes;
    int v = head;
    do {
      nodes.push_back(v);
      v = polys_.next(v);
    } while (v != head);
    return nodes;
  }

  // Nothing is queued: the polygon of `head` has no feasible ear and no greedy
  // bite. Edge splitting, then the thinnest bites, then the exhaustive search,
  // then (strong only) the least-deviation ear.
  void unstick(int head) {
    const std::vector<int> nodes = nodes_of(head);
    std::int64_t area = 0;
    for (int v : nodes) {
      const P a = polys_.at(v), b = polys_.at(polys_.next(v));
      area += std::int64_t(a.x) * b.y - std::int64_t(b.x) * a.y;
    }
    if (area == 0) {
      polys_.discard(head);
      return;
    }
    // Each of these queues the neighbours of what it took.
    if (split_edge(nodes) || thin_bite(nodes) || full_search(nodes)) return;
    least_deviation_ear(nodes);
  }

  // Bites (v, next(v), p) if it fits and is valid; `blocked` is set when it fits
  // but the polygon is in the way. Fit first: these triangles are thin and cheap to scan.
  bool try_apex(int v, P p, std::size_t& counter, bool& blocked) {
    if (p.x < 0 || p.y < 0 || p.x >= h_.width || p.y >= h_.height) return false;
    const int b = polys_.next(v);
    const P a = polys_.at(v), pb = polys_.at(b);
    if (p == a || p == pb || cross(a, pb, p) <= 0 || !feasible(a, pb, p)) return false;
    const int ip = polys_.node_at(polys_[v].polygon, p);
    if (!fits(a, pb, p, ip < 0 || ip != polys_.next(b), ip < 0 || ip != polys_.prev(v))) return false;
    if (!valid_bite(v, p, ip)) {
      blocked = true;
      return false;
    }
    ++counter;
    bite(v, p, ip);
    return true;
  }

  // Edge splitting: the longest edges first, a grid point just inside near their
  // middle (or a third, a quarter of the way), making a thin feasible triangle.
  bool split_edge(std::vector<int> nodes) {
    const auto length2 = [&](int v) {
      const P e = polys_.at(polys_.next(v)) - polys_.at(v);
      return std::int64_t(e.x) * e.x + std::int64_t(e.y) * e.y;
    };
    std::stable_sort(nodes.begin(), nodes.end(), [&](int x, int y) { return length2(x) > length2(y); });
    for (int v : nodes) {
      const P a = polys_.at(v), b = polys_.at(polys_.next(v));
      if (memo_[std::size_t(v)].split_failed_next == b) continue;
      const glm::dvec2 e(b - a);
      const double len = glm::length(e);
      const glm::dvec2 normal(-e.y / len, e.x / len);
      bool blocked = false;
      for (double f : {0.5, 1.0 / 3, 2.0 / 3, 0.25, 0.75})
        for (double t : {0.5, 1.0, 1.5, 2.0, 3.0}) {
          const glm::dvec2 c = glm::dvec2(a) + e * f + normal * t;
          if (try_apex(v, P(int(std::lround(c.x)), int(std::lround(c.y))), stats_.edge_splits, blocked)) return true;
        }
      if (!blocked) memo_[std::size_t(v)].split_failed_next = b;  // nothing fits there, whatever the polygon does
    }
    return false;
  }

  // Thin bites: for each edge, the apexes of for_each_thin_apex. Always weakly
  // feasible where nothing blocks them; under strong, when their edges fit.
  bool thin_bite(const std::vector<int>& nodes) {
    for (int v : nodes) {
      if (!alive(v)) continue;
      const P a = polys_.at(v), b = polys_.at(polys_.next(v));
      if (memo_[std::size_t(v)].thin_failed_next == b) continue;
      bool blocked = false;
      const int g = std::gcd(std::abs(b.x - a.x), std::abs(b.y - a.y));
      if (for_each_thin_apex(h_, a, b, 2 * g + 64, [&](P q) { return try_apex(v, q, stats_.thin_bites, blocked); }))
        return true;
      if (!blocked) memo_[std::size_t(v)].thin_failed_next = b;
    }
    return false;
  }

  // The exhaustive search that guarantees termination for weak feasibility
  // (section 6.3.3): the first feasible bite anywhere in the polygon's box.
  bool full_search(const std::vector<int>& nodes) {
    Box box{{h_.width, h_.height}, {0, 0}};
    for (int v : nodes) box.lo = glm::min(box.lo, polys_.at(v)), box.hi = glm::max(box.hi, polys_.at(v));
    bool blocked = false;
    for (int v : nodes) {
      const P a = polys_.at(v), b = polys_.at(polys_.next(v));
      for (int y = box.lo.y; y <= box.hi.y; ++y)
        for (int x = box.lo.x; x <= box.hi.x; ++x)
          if (cross(a, b, P(x, y)) > 0 && try_apex(v, P(x, y), stats_.full_searches, blocked)) return true;
    }
    return false;
  }

  // Nothing feasible at all (possible with strong feasibility): the ear that
  // deviates least, so the algorithm always ends; where no clean ear exists,
  // the least-deviating thin bite.
  void least_deviation_ear(const std::vector<int>& nodes) {
    double best = kInfinity;
    int best_v = -1;
    for (int v : nodes) {
      const int x = polys_.prev(v), y = polys_.next(v);
      const P a = polys_.at(x), tip = polys_.at(v), b = polys_.at(y);
      if (orientation(a, tip, b) <= 0 || !respects_features(a, tip, b)) continue;
      bool empty = true;
      polys_.for_each_edge_near(box_of(a, tip, b), polys_[v].polygon, [&](int k) {
        if (empty && k != x && k != v && k != y && in_closed_triangle(a, tip, b, polys_.at(k))) empty = false;
      });
      if (!empty) continue;
      const double d = error_.triangle(a, tip, b, true);
      if (d < best) best = d, best_v = v;
    }
    PVR_CHECK(best_v >= 0, "greedy-cuts: no triangle fits inside a polygon");
    ++stats_.fallbacks;
    {
      Box box{polys_.at(nodes[0]), polys_.at(nodes[0])};
      for (int v : nodes) box.lo = glm::min(box.lo, polys_.at(v)), box.hi = glm::max(box.hi, polys_.at(v));
      constexpr int kMargin = 8;
      stats_.dead_ends.push_back({box.lo.x - kMargin, box.lo.y - kMargin, box.hi.x + kMargin, box.hi.y + kMargin});
    }
    stats_.worst_fallback_deviation = std::max(stats_.worst_fallback_deviation, best);
    {
      const int x = polys_.prev(best_v), y = polys_.next(best_v);
      if (error_.triangle(polys_.at(x), polys_.at(best_v), polys_.at(y), true, true) > error_.limit()) {
        ++stats_.fallbacks_over_epsilon_at_grid_points;
      }
    }
    const int x = polys_.prev(best_v), y = polys_.next(best_v);
    output(polys_.at(x), polys_.at(best_v), polys_.at(y));
    const bool last = polys_.next(y) == x;
    polys_.remove(best_v);
    if (!last) schedule_.queue_ear(x), schedule_.queue_ear(y), schedule_.queue_bite(x);
  }

  const HeightField& h_;
  VerticalError error_;
  double bite_reach_;
  bool strong_;
  SafeEdges safe_;
  const TriangleSink& emit_;
  PolygonSet polys_;
  std::vector<NodeMemo> memo_;  // by polygon node
  std::vector<std::pair<P, P>> constraint_edges_;
  std::vector<P> constraint_points_;
  PolygonSchedule schedule_{polys_};
  GreedyCutsStats stats_;
};

}  // namespace

GreedyCutsStats greedy_cuts(const HeightField& dem, const GreedyCutsOptions& options, const TriangleSink& emit) {
  if (!(options.epsilon >= 0) || !std::isfinite(options.epsilon)) {
    throw InputError("epsilon must be a non-negative number, found " + std::to_string(options.epsilon));
  }
  if (!(options.bite_reach >= 0.5) || !(options.bite_reach <= 64)) {
    throw InputError("the bite reach must be between 0.5 and 64 edge lengths, found " +
                     std::to_string(options.bite_reach));
  }
  if (!options.features.empty()) validate_tin_features(options.features, dem);
  check_height_range(dem, dem.description.empty() ? "DEM" : dem.description);
  if (dem.width < 2 || dem.height < 2) return {};  // no grid triangle: nothing to cover
  const TriangleSink count = [](glm::ivec2, glm::ivec2, glm::ivec2) {};
  if (options.feasibility == Feasibility::Strong && !options.strict_strong) return Simplifier(dem, options, emit).run();
  if (options.feasibility == Feasibility::Strong) {
    // A pass that ran into dead ends is made again with edges free of inner grid
    // points around them, until none is left (or the passes run out: then the
    // pass with the fewest least-deviation ears is made).
    GreedyCutsOptions pass = options;
    GreedyCutsOptions best = options;
    std::size_t best_fallbacks = std::size_t(-1), passes = 0;
    for (; passes < kStrongPasses; ++passes) {
      const GreedyCutsStats s = Simplifier(dem, pass, count).run();
      if (s.fallbacks < best_fallbacks) best_fallbacks = s.fallbacks, best = pass;
      if (s.fallbacks == 0) break;
      // Around the dead ends for a few passes, then over the whole grid.
      const int margin = passes + 2 < kStrongPasses ? 8 : 1 << 30;
      for (auto b : s.dead_ends)
        pass.primitive_edge_boxes.push_back({b[0] - margin, b[1] - margin, b[2] + margin, b[3] + margin});
    }
    GreedyCutsStats made = Simplifier(dem, best, emit).run();
    made.strong_passes = std::min(passes + 1, kStrongPasses) + 1;
    return made;
  }
  if (!options.keep_smaller_strong) return Simplifier(dem, options, emit).run();
  // Weak: a strongly feasible TIN is weakly feasible too, and the strong pass's
  // look-ahead often finds fewer triangles. Count both, then make the smaller.
  const GreedyCutsStats weak = Simplifier(dem, options, count).run();
  GreedyCutsOptions strong_options = options;
  strong_options.feasibility = Feasibility::Strong;
  const GreedyCutsStats strong = Simplifier(dem, strong_options, count).run();
  const bool take_strong = strong.fallbacks_over_epsilon_at_grid_points == 0 && strong.triangles < weak.triangles;
  GreedyCutsStats chosen = Simplifier(dem, take_strong ? strong_options : options, emit).run();
  chosen.made_by_strong_pass = take_strong;
  chosen.other_pass_triangles = take_strong ? weak.triangles : strong.triangles;
  return chosen;
}

Tin greedy_cuts_tin(const HeightField& dem, const GreedyCutsOptions& options, GreedyCutsStats* stats) {
  Tin tin;
  std::unordered_map<std::uint64_t, std::uint32_t> ids;
  const auto id = [&](glm::ivec2 p) {
    auto [it, inserted] = ids.emplace(grid_point_key(p), std::uint32_t(tin.vertices.size()));
    if (inserted) tin.vertices.push_back(p);
    return it->second;
  };
  const GreedyCutsStats s = greedy_cuts(dem, options, [&](glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) {
    tin.triangles.push_back({id(a), id(b), id(c)});
  });
  if (stats) *stats = s;
  return tin;
}

}  // namespace pvr
