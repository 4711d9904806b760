#pragma once
// `pvr tin`: DEM in, TIN out (Greedy-Cuts), checked by the brute-force checker
// when statistics are asked for.
#include <string>

#include "pvr/tin/greedy_cuts.hpp"

namespace pvr {

struct TinJob {
  std::string dem;         // .asc, .dem, .hgt, .tif, or raw with raw_layout
  std::string raw_layout;  // "WxH:TYPE[:little|big][:nodata=V]" for raw files
  std::string out;         // .obj, .ply or .off (empty: no file)
  std::string stats_path;  // JSON
  GreedyCutsOptions options;
  bool georef = false;
  bool quiet = false;
};

// Returns the number of triangles. Throws InputError for bad input.
std::size_t run_tin_job(const TinJob& job);

}  // namespace pvr
