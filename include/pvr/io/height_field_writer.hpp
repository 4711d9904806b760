#pragma once
// A DEM written back out as an ESRI ASCII grid (.asc): the window or the
// generated terrain `pvr tin` simplified, for other tools to read the same
// heights (the benchmarks hand it to pydelatin). Heights are written with 17
// significant digits, so they read back bit for bit.
#include <string>

#include "pvr/io/height_field.hpp"

namespace pvr {

// NODATA samples get a value below every height (-9999 when that is free).
// Throws InputError when the file cannot be written.
void write_esri_ascii(const std::string& path, const HeightField& dem);

}  // namespace pvr
