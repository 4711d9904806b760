#pragma once
// Every format's spelling of each element type, in one table (a row a type):
// PVR's own (raw DEM layouts, messages), NRRD's, MetaImage's and legacy VTK's.
#include <optional>
#include <string>

#include "pvr/io/binary_data.hpp"

namespace pvr {

std::optional<ScalarType> pvr_scalar_type(const std::string& name);        // "int16", "float32"
std::optional<ScalarType> nrrd_scalar_type(const std::string& name);       // "short", "signed short int", ...
std::optional<ScalarType> metaimage_scalar_type(const std::string& name);  // "MET_SHORT"
std::optional<ScalarType> vtk_scalar_type(const std::string& name);        // "short"

}  // namespace pvr
