#pragma once
// A time series named as one dataset (docs/formats.md, "Time series"): a
// printf pattern (run/step_%04d.vti), a glob (run/step_*.vti), a ParaView
// collection (.pvd: <DataSet timestep= part= file=>), VTK's .series JSON, or an
// XDMF file holding a temporal collection (io/xdmf_file).
// Each step is one dataset of a format the volume or mesh registry reads, in
// one file or in several parts (pieces of one grid or mesh). Only the names and
// the times are read here; the steps' data is read when it is rendered.
#include <string>
#include <vector>

#include "pvr/core/time_selection.hpp"

namespace pvr {

struct TimeStep {
  double time = 0;                 // the file's time value; patterns and globs: the number in the name
  std::vector<std::string> files;  // its parts, in part order (most steps have one)
  int grid = -1;                   // an XDMF temporal collection's grid (files: the XDMF file); -1: none
  // "run/step_0003.vti", or "run.pvd step 3 (4 parts)", for messages.
  std::string describe() const;
};

struct TimeSeries {
  std::string spec;  // as named
  std::string how;   // "printf pattern", "glob", "ParaView collection", "VTK .series"
  std::vector<TimeStep> steps;
};

// Whether `spec` names a series rather than one dataset: a .pvd or .series
// file, a pattern with one integer conversion (%d, %04d), or a glob (* ? [).
bool is_time_series(const std::string& spec);

// The steps, in time order (patterns and globs: numeric order of the step
// number in the name). Throws InputError naming the file (and its line or
// offset) for a pattern that matches nothing, a gap in a pattern's numbers, a
// step's file that is missing, times that are not increasing, or a malformed
// collection.
TimeSeries read_time_series(const std::string& spec);

// The one step `selection` picks of the series `spec` (the pipeline's data-reading
// rank reads a series a step at a time); an InputError if it picks several.
TimeStep selected_step(const std::string& spec, const TimeSelection& selection);

// One line for help texts: the ways a series is named.
extern const char* const kTimeSeriesHelp;

// The steps a selection takes (TimeSelection::select on the series' times).
std::vector<std::size_t> select_steps(const TimeSeries& series, const TimeSelection& selection);

}  // namespace pvr
