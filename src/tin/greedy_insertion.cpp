#include "pvr/tin/greedy_insertion.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include "domain_polygons.hpp"
#include "grid_predicates.hpp"
#include "pvr/core/error.hpp"
#include "vertical_error.hpp"

namespace pvr {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo {
  bool in_domain = false;
  std::uint64_t stamp = 0;  // heap entries for an older stamp are stale
};
using Vb = CGAL::Triangulation_vertex_base_2<Kernel>;
using Fb =
    CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel, CGAL::Constrained_triangulation_face_base_2<Kernel>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using Face = Cdt::Face_handle;
using P = glm::ivec2;

struct Candidate {
  double error;
  P point;
  Face face;
  std::uint64_t stamp;
  bool operator<(const Candidate& o) const { return error < o.error; }
};

class Inserter {
 public:
  Inserter(const HeightField& dem, double eps) : h_(dem), eps_(eps), error_(dem, eps, false) {
    tolerance_ = error_.limit() - eps;
  }

  GreedyInsertionStats run(const TriangleSink& emit) {
    const auto plan = tin_detail::plan_domain(h_, {}, [this](P a, P b, int) { return run_fits(a, b); });
    for (const auto& loop : plan.loops)
      for (std::size_t i = 0; i < loop.size(); ++i)
        cdt_.insert_constraint(point(loop[i]), point(loop[(i + 1) % loop.size()]));
    for (auto f = cdt_.finite_faces_begin(); f != cdt_.finite_faces_end(); ++f) rescan(f);
    while (!heap_.empty()) {
      const Candidate c = heap_.top();
      heap_.pop();
      if (c.face->info().stamp != c.stamp) continue;  // the face has changed since
      if (c.error <= eps_ + tolerance_) break;
      const std::size_t vertices_before = cdt_.number_of_vertices();
      const auto v = cdt_.insert(point(c.point), c.face);
      // The worst point is never a vertex (rescan skips them), so each insertion adds
      // one: without that guard, a vertex reported as worst would be inserted forever.
      PVR_CHECK(cdt_.number_of_vertices() > vertices_before,
                "greedy insertion: the worst point of a triangle is already a vertex");
      ++stats_.insertions;
      auto f = cdt_.incident_faces(v), done = f;
      do {
        if (!cdt_.is_infinite(f)) rescan(f);
      } while (++f != done);
      peak_heap_ = std::max(peak_heap_, heap_.size());
    }
    stats_.peak_bytes = cdt_.number_of_vertices() * sizeof(Tds::Vertex) + cdt_.number_of_faces() * sizeof(Tds::Face) +
                        peak_heap_ * sizeof(Candidate);
    for (auto f = cdt_.finite_faces_begin(); f != cdt_.finite_faces_end(); ++f) {
      if (!f->info().in_domain) continue;
      const auto g = [&](int i) {
        return P(int(std::lround(f->vertex(i)->point().x())), int(std::lround(f->vertex(i)->point().y())));
      };
      emit(g(0), g(1), g(2));
      ++stats_.triangles;
    }
    return stats_;
  }

 private:
  static Kernel::Point_2 point(P p) { return {double(p.x), double(p.y)}; }
  double z(P p) const { return h_.at(p.x, p.y); }

  bool run_fits(P a, P b) const {  // along a grid line: its samples
    const int n = std::max(std::abs(b.x - a.x), std::abs(b.y - a.y));
    const P step = (b - a) / std::max(n, 1);
    for (int s = 1; s < n; ++s)
      if (std::abs(z(a) + (z(b) - z(a)) * double(s) / n - z(a + step * s)) > eps_ + tolerance_) return false;
    return true;
  }

  // A face is inside the domain when the grid triangle under its centroid is valid.
  bool in_domain(P a, P b, P c) const {
    const double x = (a.x + b.x + c.x) / 3.0, y = (a.y + b.y + c.y) / 3.0;
    const int sx = std::clamp(int(std::floor(x)), 0, h_.width - 2),
              sy = std::clamp(int(std::floor(y)), 0, h_.height - 2);
    return h_.grid_triangle_valid(sx, sy, x - sx >= y - sy);
  }

  void rescan(Face f) {
    const auto g = [&](int i) {
      return P(int(std::lround(f->vertex(i)->point().x())), int(std::lround(f->vertex(i)->point().y())));
    };
    const P a = g(0), b = g(1), c = g(2);
    f->info().stamp = ++stamp_;
    f->info().in_domain = in_domain(a, b, c);
    if (!f->info().in_domain) return;
    if (tin_detail::cross(a, b, c) <= 0) return;
    P worst_point{};
    const double worst = error_.worst_point(a, b, c, worst_point);
    if (worst > eps_ + tolerance_) heap_.push({worst, worst_point, f, f->info().stamp});
  }

  const HeightField& h_;
  double eps_, tolerance_ = 0;
  tin_detail::VerticalError error_;
  Cdt cdt_;
  std::priority_queue<Candidate> heap_;
  std::uint64_t stamp_ = 0;
  std::size_t peak_heap_ = 0;
  GreedyInsertionStats stats_;
};

}  // namespace

GreedyInsertionStats greedy_insertion(const HeightField& dem, double epsilon, const TriangleSink& emit) {
  if (!(epsilon >= 0) || !std::isfinite(epsilon)) {
    throw InputError("epsilon must be a non-negative number, found " + std::to_string(epsilon));
  }
  check_height_range(dem, dem.description.empty() ? "DEM" : dem.description);
  if (dem.width < 2 || dem.height < 2) return {};
  return Inserter(dem, epsilon).run(emit);
}

}  // namespace pvr
