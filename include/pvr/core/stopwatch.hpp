#pragma once
// Wall-clock seconds since a steady-clock time point: how every time PVR
// reports (frames, loads, merges, compositing, TINs) is taken.
#include <chrono>

namespace pvr {

inline double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace pvr
