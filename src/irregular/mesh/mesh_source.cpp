#include "pvr/irregular/mesh/mesh_source.hpp"

#include "pvr/core/file_names.hpp"
#include "pvr/core/strings.hpp"
#include "pvr/io/time_series.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "pvr/irregular/mesh/vtk_xml_mesh.hpp"

namespace pvr {

const KnobTable<MeshSource>& mesh_source_knobs() {
  using S = MeshSource;
  static const KnobTable<S> table([] {
    Knob<S> field = text_knob<S>({.name = "field", .help = "PLOT3D quantity of the --q file"}, &S::field,
                                 [](const std::string& v, const Spelling& sp) {
                                   const std::vector<std::string> names(kPlot3dFields.begin(), kPlot3dFields.end());
                                   if (std::find(names.begin(), names.end(), v) == names.end())
                                     throw sp.refuse_choice(names, v);
                                   return v;
                                 });
    field.kind = KnobKind::Choice;
    field.choices.assign(kPlot3dFields.begin(), kPlot3dFields.end());
    return std::vector<Knob<S>>{
        text_knob<S>({.name = "q", .help = "PLOT3D Q file (on the renderer's machine): the dataset is its XYZ grid"},
                     &S::q_file, [](const std::string& v, const Spelling&) { return trim(v); }),
        field,
        integer_knob<S>({.name = "stride",
                         .help = "PLOT3D: keep every Nth grid line (a coarser mesh)",
                         .expected = "a stride in 1..1048576"},
                        &S::stride, 1, 1 << 20),
    };
  }());
  return table;
}

TetMesh load_mesh(const std::string& dataset, const std::string& array, const MeshSource& source) {
  if (!source.q_file.empty()) {
    if (!array.empty())
      throw InputError("--array applies to VTK XML files; a PLOT3D grid's quantity is chosen with --field");
    return read_plot3d(dataset, source.q_file, source.field, nullptr, source.stride);
  }
  if (source.stride != 1) throw InputError("--stride applies to PLOT3D grids (with --q) only");
  return read_tet_mesh(dataset, array);
}

}  // namespace pvr

namespace pvr {

TetMesh load_mesh_step(const TimeStep& step, const std::string& array, const MeshSource& source) {
  if (!source.q_file.empty()) throw InputError("--q: a PLOT3D grid is one dataset, not a time series");
  if (step.grid >= 0) return read_xdmf_mesh(step.files.at(0), step.grid, array);
  if (step.files.size() == 1) return load_mesh(step.files[0], array, source);
  VtkMeshIndex index;
  index.path = step.describe();
  for (const std::string& f : step.files) {
    if (file_extension(f) != ".vtu")
      throw input_error(f, "a part of " + index.path + ": parts of a mesh are read from .vtu files");
    index.files.push_back(f);
  }
  index.array = read_vtk_mesh_index(step.files[0], array).array;
  std::vector<int> all(index.files.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = int(i);
  return read_vtk_mesh_pieces(index, all);
}

TetMesh load_job_mesh(const std::string& dataset, const TimeSelection& time, const std::string& array,
                      const MeshSource& source) {
  if (!is_time_series(dataset)) return load_mesh(dataset, array, source);
  return load_mesh_step(selected_step(dataset, time), array, source);
}

}  // namespace pvr
