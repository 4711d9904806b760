#pragma once
// Readers for regular volumes. Each returns a Volume of float samples with the
// file's voxel spacing, or throws InputError naming the file, the line or byte
// offset, and what was expected there.
#include <string>

#include "pvr/core/format_registry.hpp"
#include "pvr/core/volume.hpp"

namespace pvr {

Volume read_slc(const std::string& path);                    // VolVis SLC, RLE or raw slices
Volume read_nrrd(const std::string& path);                   // .nrrd (attached) or .nhdr (detached)
Volume read_metaimage(const std::string& path);              // .mhd (detached) or .mha (local data)
Volume read_vtk_structured_points(const std::string& path);  // legacy VTK, ASCII or BINARY
// An XDMF file's regular grid `grid` (io/xdmf_file), its node scalar `array` (empty: the first).
Volume read_xdmf_volume(const std::string& path, int grid, const std::string& array);

// Every volume format, one row each (docs/formats.md): the procedural
// gen:blobs:SIZE, SLC, NRRD, MetaImage, legacy VTK, VTK XML .vti and .pvti.
const FormatRegistry<Volume>& volume_formats();

// Reads `spec` with its format (`array`: the point-data array of a format that
// holds several; empty: its active scalars) and checks the geometry.
Volume read_volume(const std::string& spec, const std::string& array = "");

// One step of a time series: its file, or its parts (.vti pieces of one grid).
struct TimeStep;
Volume read_volume_step(const TimeStep& step, const std::string& array = "");
// A job's dataset: `spec`, or the one step `time` selects when spec is a series.
struct TimeSelection;
Volume read_job_volume(const std::string& spec, const TimeSelection& time, const std::string& array);

}  // namespace pvr
