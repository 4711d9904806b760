#pragma once
// What the DEM readers share (each in a file of its own, height_field.cpp holding their registry).
#include <optional>

#include "pvr/io/height_field.hpp"

namespace pvr {

// No side of a grid beyond what an int indexes (and HeightField::allocate's 2e9 samples bound the product).
inline constexpr long long kMaxGridSide = 2000000000;

// Heights from a NODATA-able source: a NaN or infinite value is never a height.
void set_dem_height(HeightField& hf, std::size_t i, double v, const std::optional<double>& nodata);

}  // namespace pvr
