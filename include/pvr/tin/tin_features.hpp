#pragma once
// Structural fidelity (section 6.3.2): grid points and segments the TIN must
// keep as vertices and edges. File format (docs/formats.md):
//   # comment
//   point COLUMN ROW
//   line  C0 R0 C1 R1 [C2 R2 ...]     a polyline of edge features
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "pvr/io/height_field.hpp"
#include "pvr/tin/tin.hpp"

namespace pvr {

struct TinFeatures {
  std::vector<glm::ivec2> points;
  std::vector<std::pair<glm::ivec2, glm::ivec2>> edges;
  // Where they were read (read_tin_features), for messages: the file and each one's line.
  std::string source;
  std::vector<int> point_lines, edge_lines;
  bool empty() const { return points.empty() && edges.empty(); }
};

TinFeatures read_tin_features(const std::string& path);  // InputError with file:line

// Throws InputError (naming the feature, and its file and line when read from
// one) for one outside the grid, on NODATA,
// crossing a NODATA hole, or crossing another edge feature between grid points.
void validate_tin_features(const TinFeatures& features, const HeightField& dem);

// The checker's side: every point is a TIN vertex and every edge feature is a
// union of TIN edges.
struct FeatureCheck {
  std::size_t missing_points = 0, broken_edges = 0;
  std::string first_problem;
  bool ok() const { return missing_points == 0 && broken_edges == 0; }
};
FeatureCheck check_tin_features(const Tin& tin, const TinFeatures& features);

}  // namespace pvr
