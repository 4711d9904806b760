#pragma once
// `pvr info FILE`: what a dataset holds, read as `pvr render` would read it —
// its kind and format, a volume's dims, spacing and voxel type or a mesh's
// vertex, tetrahedron and component counts, every point-data array of a VTK
// XML file with its type and (one component) range, and a time series' steps
// with their times and files.
#include <string>

#include <nlohmann/json.hpp>

namespace pvr {

// The description as JSON. Throws InputError for what `pvr render` would refuse.
nlohmann::json dataset_info(const std::string& spec);

// The description as lines of text for a terminal.
std::string dataset_info_text(const nlohmann::json& info);

}  // namespace pvr
