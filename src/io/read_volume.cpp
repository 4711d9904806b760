// The volume formats' registry: one row a format.
#include "pvr/core/error.hpp"
#include "pvr/io/procedural_volume.hpp"
#include "pvr/io/time_series.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/io/vtk_xml_image.hpp"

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

Volume read_volume(const std::string& spec, const std::string& array) { return volume_formats().read(spec, array); }

Volume read_volume_step(const TimeStep& step, const std::string& array) {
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
