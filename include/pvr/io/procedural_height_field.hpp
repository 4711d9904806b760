#pragma once
// Generated DEMs for the tests and benchmarks, deterministic on every machine:
// "gen:KIND:WxH[:SEED]" with KIND one of
//   fractal  fBm terrain (value noise, 8 octaves): mountains and valleys, heights ~0..1000
//   flat     a constant 100
//   spike    flat with one tall sample in the middle
//   ridge    a tent-shaped ridge along the columns
//   step     a fault: two flat halves 30 apart
//   noise    white noise in [-5, 5]
//   islands  fractal with NODATA lakes (every sample below a level) and a NODATA border strip
#include <string>

#include "pvr/io/height_field.hpp"

namespace pvr {

bool is_procedural_height_field(const std::string& spec);     // "gen:..." (what the DEM readers take as generated)
bool names_procedural_height_field(const std::string& spec);  // and of one of those kinds (not a generated volume)
HeightField make_procedural_height_field(const std::string& spec);  // throws InputError

}  // namespace pvr
