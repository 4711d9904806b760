#pragma once
// What a mesh dataset is read with besides its path and array: a PLOT3D grid's
// Q file, the quantity to render and the stride (docs/formats.md).
#include <string>

#include "pvr/core/knob_table.hpp"
#include "pvr/irregular/mesh/tet_mesh.hpp"

namespace pvr {

struct MeshSource {
  std::string q_file;  // PLOT3D Q file: the dataset is its XYZ grid (empty: not PLOT3D)
  std::string field = "density";
  int stride = 1;  // PLOT3D: every stride-th grid line
};

// The knobs, in their wire order: q, field, stride.
const KnobTable<MeshSource>& mesh_source_knobs();

// The finished mesh of `dataset`: a PLOT3D grid when source has a Q file, else
// the file its format reads (`array`: VTK XML files' point-data array). Throws
// InputError for bad input, or options that do not apply to the dataset.
TetMesh load_mesh(const std::string& dataset, const std::string& array, const MeshSource& source);

// One step of a time series: its file, or its parts (.vtu pieces of one mesh,
// a point several parts share becoming one vertex). PLOT3D grids are not series.
struct TimeStep;
TetMesh load_mesh_step(const TimeStep& step, const std::string& array, const MeshSource& source);
// A job's mesh: `dataset`, or the one step `time` selects when it is a series.
struct TimeSelection;
TetMesh load_job_mesh(const std::string& dataset, const TimeSelection& time, const std::string& array,
                      const MeshSource& source);

}  // namespace pvr
