#pragma once
// Each format's spelling of voxel element types.
#include <optional>
#include <string>

#include "pvr/io/binary_data.hpp"

namespace pvr {

std::optional<ScalarType> nrrd_scalar_type(const std::string& name);
std::optional<ScalarType> metaimage_scalar_type(const std::string& name);
std::optional<ScalarType> vtk_scalar_type(const std::string& name);

}  // namespace pvr
