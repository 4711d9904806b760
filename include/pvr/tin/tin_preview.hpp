#pragma once
// The dissertation's Figures 27-33: the DEM hill-shaded (NODATA dark blue),
// the TIN's edges drawn over it in red. Images are at least ~800 pixels wide:
// small DEMs are enlarged by a whole factor.
#include <string>
#include <vector>

#include "pvr/core/image.hpp"
#include "pvr/io/height_field.hpp"
#include "pvr/tin/tin.hpp"

namespace pvr {

Image tin_preview(const HeightField& dem, const Tin& tin);

}  // namespace pvr
