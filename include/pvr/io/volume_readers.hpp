#pragma once
// Readers for regular volumes. Each returns a Volume of float samples with the
// file's voxel spacing, or throws InputError naming the file, the line or byte
// offset, and what was expected there.
#include <string>

#include "pvr/core/volume.hpp"

namespace pvr {

Volume read_slc(const std::string& path);                     // VolVis SLC, RLE or raw slices
Volume read_nrrd(const std::string& path);                    // .nrrd (attached) or .nhdr (detached)
Volume read_metaimage(const std::string& path);               // .mhd (detached) or .mha (local data)
Volume read_vtk_structured_points(const std::string& path);   // legacy VTK, ASCII or BINARY

// Picks the reader by extension (.vti and .pvti: vtk_xml_image.hpp, where
// `array` names the point-data array; empty: the active scalars); "gen:NAME:SIZE"
// makes a procedural volume (see procedural_volume.hpp).
Volume read_volume(const std::string& spec, const std::string& array = "");

}  // namespace pvr
