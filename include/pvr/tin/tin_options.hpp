#pragma once
// What every TIN method holds to, whichever makes the TIN (Greedy-Cuts,
// greedy insertion, decimation): the vertical error, where it is measured,
// and the features kept.
#include "pvr/core/enum_names.hpp"
#include "pvr/tin/tin_features.hpp"

namespace pvr {

// Weak: the error holds at the DEM's grid points; strong: on the whole
// surface (every grid-edge crossing too).
enum class Feasibility { Weak, Strong };
inline constexpr EnumNames<Feasibility, 2> kFeasibilityNames{
    "feasibility", {{{Feasibility::Weak, "weak"}, {Feasibility::Strong, "strong"}}}};

struct TinOptions {
  double epsilon = 1.0;
  Feasibility feasibility = Feasibility::Weak;
  TinFeatures features;  // kept as TIN vertices and edges (section 6.3.2)
};

}  // namespace pvr
