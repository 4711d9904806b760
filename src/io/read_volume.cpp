// The volume formats' registry: one row a format.
#include <cmath>

#include "pvr/core/error.hpp"
#include "pvr/io/procedural_volume.hpp"
#include "pvr/io/time_series.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/io/vtk_xml_image.hpp"
#include "pvr/io/xdmf_file.hpp"

namespace pvr {
namespace {

// A reader of one field: the array is the registry's to refuse.
template <Volume (*Read)(const std::string&)>
Volume one_field(const std::string& path, const std::string&) {
  Volume v = Read(path);
  check_volume_geometry(v, path);
  return v;
}

Volume vtk_image(const std::string& path, const std::string& array) {
  Volume v = read_vtk_image(path, array);
  check_volume_geometry(v, path);
  return v;
}

}  // namespace

const FormatRegistry<Volume>& volume_formats() {
  static const FormatRegistry<Volume> registry(
      "volume",
      {
          {"procedural volume",
           {},
           "gen:blobs:SIZE (e.g. gen:blobs:512, gen:blobs:512x512x1024): the project's own blobs",
           0,
           [](const std::string& spec, const std::string&) { return make_procedural_volume(spec); },
           [](const std::string& spec) { return spec.rfind("gen:", 0) == 0; },
           {}},
          {"VolVis SLC", {".slc"}, "8-bit slices, run-length encoded or raw", 0, one_field<read_slc>, {}, {}},
          {"NRRD",
           {".nrrd", ".nhdr"},
           "attached (.nrrd) or detached (.nhdr + data) raw, gzip or ASCII data",
           0,
           one_field<read_nrrd>,
           {},
           {}},
          {"MetaImage",
           {".mhd", ".mha"},
           "detached (.mhd + .raw) or local (.mha) data",
           0,
           one_field<read_metaimage>,
           {},
           {}},
          {"legacy VTK",
           {".vtk"},
           "STRUCTURED_POINTS, ASCII or BINARY, its first scalars",
           0,
           one_field<read_vtk_structured_points>,
           {},
           {}},
          {"VTK XML image",
           {".vti"},
           "ImageData: any point-data array (--array), ascii, base64, raw or zlib",
           kHoldsArrays,
           vtk_image,
           {},
           {}},
          {"XDMF",
           {".xdmf", ".xmf"},
           "XDMF 3 over HDF5: a 3DCoRectMesh or evenly spaced 3DRectMesh, its node scalars (--array); a temporal "
           "collection is a time series",
           kHoldsArrays | kHoldsTimeSteps,
           [](const std::string& path, const std::string& array) { return read_xdmf_volume(path, 0, array); },
           {},
           [](const std::string& path) {
             const XdmfFile f(path);
             return f.grids().front().regular();
           }},
          {"VTK XML parallel image",
           {".pvti"},
           "PImageData: pieces in .vti files, read in place by the ranks that need them",
           kHoldsArrays | kHoldsPieces,
           vtk_image,
           {},
           {}},
      },
      "gen:blobs:SIZE");
  return registry;
}

Volume read_xdmf_volume(const std::string& path, int grid, const std::string& array) {
  const XdmfFile f(path);
  const XdmfGrid& g = f.grids().at(std::size_t(grid));
  if (!g.regular())
    throw f.error(g.offset,
                  "grid \"" + g.name + "\" is a " + g.topology + " mesh, not a regular grid: render it as a mesh");
  const XdmfAttribute& a = f.scalar(g, array);
  const std::vector<double> values =
      f.values(a.data, (long long)g.dims.x * g.dims.y * g.dims.z, "attribute \"" + a.name + "\"");
  Volume v;
  allocate_volume(v, g.dims, path);
  v.spacing = g.spacing;
  v.description = path + (f.temporal() ? " (grid " + std::to_string(grid) + ")" : std::string());
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::abs(values[i]) > 3.4e38)
      throw f.error(a.data.offset, "a value of \"" + a.name + "\" does not fit a float");
    v.values[i] = float(values[i]);
  }
  v.update_range();
  check_volume_geometry(v, path);
  return v;
}

Volume read_volume(const std::string& spec, const std::string& array) { return volume_formats().read(spec, array); }

Volume read_volume_step(const TimeStep& step, const std::string& array) {
  if (step.grid >= 0) return read_xdmf_volume(step.files.at(0), step.grid, array);
  if (step.files.size() == 1) return read_volume(step.files[0], array);
  const std::string name = step.describe();
  const VtkImageIndex index = read_vtk_image_parts_index(step.files, array, name);
  Volume v = read_vtk_image_block(index, glm::ivec3(0), index.dims() - 1);
  check_volume_geometry(v, name);
  return v;
}

Volume read_job_volume(const std::string& spec, const TimeSelection& time, const std::string& array) {
  if (!is_time_series(spec)) return read_volume(spec, array);
  return read_volume_step(selected_step(spec, time), array);
}

}  // namespace pvr
