#pragma once
// Test meshes made by the TetGen program from piecewise-linear complexes: a
// cube with an internal cavity, a torus, two disjoint spheres, a nonconvex
// L-shape, and a cube holding a tiny cube (cells spanning 1:100,000). The
// scalar is a smooth function of position written as the first point
// attribute, and the result read back with pvr's TetGen reader.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "test_support.hpp"

namespace pvr::test {

// A piecewise-linear complex: points, polygonal facets, hole points.
struct Plc {
  std::vector<glm::dvec3> points;
  std::vector<std::vector<int>> facets;
  std::vector<glm::dvec3> holes;

  int add(glm::dvec3 p) {
    points.push_back(p);
    return int(points.size()) - 1;
  }
  void add_box(glm::dvec3 lo, glm::dvec3 hi) {
    int c[8];
    for (int i = 0; i < 8; ++i) c[i] = add({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
    facets.insert(facets.end(), {{c[0], c[1], c[3], c[2]},
                                 {c[4], c[5], c[7], c[6]},
                                 {c[0], c[1], c[5], c[4]},
                                 {c[2], c[3], c[7], c[6]},
                                 {c[0], c[2], c[6], c[4]},
                                 {c[1], c[3], c[7], c[5]}});
  }
  // A closed surface from a (u, v) grid: u wraps; v wraps (torus) or ends in poles.
  void add_surface(int nu, int nv, bool wrap_v, const std::function<glm::dvec3(double, double)>& at) {
    const int base = int(points.size());
    const int rows = wrap_v ? nv : nv - 1;  // rings (without poles)
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < nu; ++i) add(at(double(i) / nu, wrap_v ? double(j) / nv : double(j + 1) / nv));
    const auto id = [&](int i, int j) { return base + (j % rows) * nu + (i % nu); };
    for (int j = 0; j < (wrap_v ? rows : rows - 1); ++j)
      for (int i = 0; i < nu; ++i) {
        facets.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        facets.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    if (!wrap_v) {
      const int south = add(at(0, 0)), north = add(at(0, 1));
      for (int i = 0; i < nu; ++i) {
        facets.push_back({south, id(i + 1, 0), id(i, 0)});
        facets.push_back({north, id(i, rows - 1), id(i + 1, rows - 1)});
      }
    }
  }
};

inline double default_scalar(const glm::dvec3& p) { return std::sin(2.0 * p.x) + 0.5 * p.y + 0.3 * p.z * p.z; }

// Runs `tetgen -p<switches>Q` on the complex in `dir` and reads the mesh.
inline TetMesh tetgen_mesh(const TempDir& dir, const std::string& name, const Plc& plc, const std::string& switches,
                           const std::function<double(const glm::dvec3&)>& scalar = default_scalar) {
  std::ostringstream poly;
  poly.precision(17);
  poly << plc.points.size() << " 3 0 0\n";
  for (std::size_t i = 0; i < plc.points.size(); ++i)
    poly << i << ' ' << plc.points[i].x << ' ' << plc.points[i].y << ' ' << plc.points[i].z << '\n';
  poly << plc.facets.size() << " 0\n";
  for (const auto& f : plc.facets) {
    poly << "1\n" << f.size();
    for (int v : f) poly << ' ' << v;
    poly << '\n';
  }
  poly << plc.holes.size() << '\n';
  for (std::size_t i = 0; i < plc.holes.size(); ++i)
    poly << i << ' ' << plc.holes[i].x << ' ' << plc.holes[i].y << ' ' << plc.holes[i].z << '\n';
  poly << "0\n";
  const std::string path = dir.write(name + ".poly", poly.str());
  const CommandResult r = run_command("tetgen -p" + switches + "Q " + path + " 2>&1");
  if (r.exit_code != 0) throw std::runtime_error("tetgen failed on " + path + ": " + r.output);
  // The scalar as the first attribute of every point.
  const std::string stem = dir.path() + "/" + name + ".1";
  std::ifstream in(stem + ".node");
  std::size_t n = 0;
  int dim = 0, attributes = 0, markers = 0;
  in >> n >> dim >> attributes >> markers;
  std::ostringstream node;
  node.precision(17);
  node << n << " 3 1 0\n";
  for (std::size_t i = 0; i < n; ++i) {
    long index;
    glm::dvec3 p;
    in >> index >> p.x >> p.y >> p.z;
    for (int a = 0; a < attributes + markers; ++a) {
      double skip;
      in >> skip;
    }
    node << index << ' ' << p.x << ' ' << p.y << ' ' << p.z << ' ' << scalar(p) << '\n';
  }
  if (!in) throw std::runtime_error(stem + ".node: could not be read back");
  in.close();
  dir.write(name + ".1.node", node.str());
  return read_tetgen(stem + ".node");
}

inline TetMesh cube_with_cavity(const TempDir& dir) {
  Plc plc;
  plc.add_box({-1, -1, -1}, {1, 1, 1});
  plc.add_box({-0.3, -0.45, -0.2}, {0.5, 0.35, 0.4});
  plc.holes.push_back({0.1, -0.05, 0.1});
  return tetgen_mesh(dir, "cavity", plc, "q1.5a0.004");
}

inline TetMesh torus(const TempDir& dir) {
  Plc plc;
  constexpr double kTwoPi = 6.283185307179586;
  plc.add_surface(32, 12, true, [](double u, double v) {
    const double a = kTwoPi * u, b = kTwoPi * v;
    return glm::dvec3((1.0 + 0.4 * std::cos(b)) * std::cos(a), (1.0 + 0.4 * std::cos(b)) * std::sin(a),
                      0.4 * std::sin(b));
  });
  return tetgen_mesh(dir, "torus", plc, "q1.5a0.003");
}

inline TetMesh two_spheres(const TempDir& dir) {
  Plc plc;
  constexpr double kPi = 3.141592653589793;
  for (const glm::dvec3 centre : {glm::dvec3(-1.1, 0, 0), glm::dvec3(1.0, 0.35, -0.2)}) {
    plc.add_surface(20, 10, false, [&](double u, double v) {
      const double a = 2 * kPi * u, b = kPi * (v - 0.5);
      return centre + 0.75 * glm::dvec3(std::cos(b) * std::cos(a), std::cos(b) * std::sin(a), std::sin(b));
    });
  }
  return tetgen_mesh(dir, "spheres", plc, "q1.5a0.003");
}

inline TetMesh l_shape(const TempDir& dir) {
  Plc plc;
  const double xy[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  std::vector<int> bottom, top;
  for (const auto& p : xy) bottom.push_back(plc.add({p[0], p[1], 0}));
  for (const auto& p : xy) top.push_back(plc.add({p[0], p[1], 0.8}));
  plc.facets.push_back(bottom);
  plc.facets.push_back(top);
  for (int i = 0; i < 6; ++i) plc.facets.push_back({bottom[i], bottom[(i + 1) % 6], top[(i + 1) % 6], top[i]});
  return tetgen_mesh(dir, "lshape", plc, "q1.5a0.004");
}

// A unit cube holding a cube of edge 5e-6 (its faces internal facets): TetGen
// grades the cells from the tiny cube's size to the big one's (edges 1:140,000).
inline TetMesh graded_cube(const TempDir& dir) {
  Plc plc;
  plc.add_box({0, 0, 0}, {1, 1, 1});
  plc.add_box({0.31, 0.42, 0.53}, {0.31 + 5e-6, 0.42 + 5e-6, 0.53 + 5e-6});
  return tetgen_mesh(dir, "graded", plc, "q1.8", [](const glm::dvec3& p) {
    return 1.0 / (1.0 + 1e3 * glm::length(p - glm::dvec3(0.31, 0.42, 0.53))) + 0.3 * p.x;
  });
}

}  // namespace pvr::test
