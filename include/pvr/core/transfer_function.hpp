#pragma once
// Piecewise-linear RGBA transfer function over scalar value.
//
// Text form: one control point a line, "scalar r g b opacity", '#' starts a
// comment. List form (Tcl-friendly): the same numbers as a flat list, or as a
// list of 5-element lists: "{10 1 0.5 0 0} {200 1 1 1 0.2}".
// Colours and opacity are in [0,1]; opacity is per voxel unit of length.
// Outside the control points the end values are held (clamped).
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "pvr/core/format_registry.hpp"

namespace pvr {

struct ControlPoint {
  double scalar = 0;
  glm::dvec3 colour{0};
  double opacity = 0;  // unit opacity O in [0,1]
};

struct ColourOpacity {
  glm::dvec3 colour{0};
  double opacity = 0;
};

class TransferFunction {
 public:
  // Validates: at least one point, finite values, colours and opacity in [0,1],
  // scalars non-decreasing. `source` names the origin in error messages.
  explicit TransferFunction(std::vector<ControlPoint> points, const std::string& source = "transfer function");

  static TransferFunction parse_text(std::string_view text, const std::string& source);
  static TransferFunction read_file(const std::string& path);
  static TransferFunction parse_list(std::string_view list, const std::string& source = "transfer function list");

  // Exact evaluation (the reference mode uses this directly).
  ColourOpacity evaluate(double scalar) const;
  // True when opacity is nonzero anywhere in [lo, hi].
  bool opacity_nonzero_in(double lo, double hi) const;

  const std::vector<ControlPoint>& points() const { return points_; }
  double min_scalar() const { return points_.front().scalar; }
  double max_scalar() const { return points_.back().scalar; }

  std::string to_text() const;
  std::string to_list() const;

 private:
  std::vector<ControlPoint> points_;
};

// The transfer-function formats, one row each: an inline list "{s r g b o} ..."
// (any '{' makes it a list) and the text file (any other name) of docs/formats.md.
const FormatRegistry<TransferFunction>& transfer_function_formats();
// The spec in its format.
TransferFunction load_transfer_function(const std::string& spec);

}  // namespace pvr
