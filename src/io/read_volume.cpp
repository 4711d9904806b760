#include "pvr/core/error.hpp"
#include "pvr/io/header_lines.hpp"
#include "pvr/io/procedural_volume.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/io/vtk_xml_image.hpp"

namespace pvr {

namespace {

Volume read_by_extension(const std::string& spec, const std::string& array) {
  const auto dot = spec.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : to_lower(spec.substr(dot));
  if (ext == ".vti" || ext == ".pvti") return read_vtk_image(spec, array);
  if (!array.empty()) throw input_error(spec, "--array names a point-data array of a VTK XML file (.vti, .pvti); this is a " + ext + " file");
  if (ext == ".slc") return read_slc(spec);
  if (ext == ".nrrd" || ext == ".nhdr") return read_nrrd(spec);
  if (ext == ".mhd" || ext == ".mha") return read_metaimage(spec);
  if (ext == ".vtk") return read_vtk_structured_points(spec);
  throw input_error(spec, "unknown volume format '" + ext +
                              "', expected .slc, .nrrd, .nhdr, .mhd, .mha, .vtk, .vti, .pvti or gen:blobs:SIZE");
}

}  // namespace

Volume read_volume(const std::string& spec, const std::string& array) {
  if (spec.rfind("gen:", 0) == 0) {
    if (!array.empty()) throw InputError("--array names a point-data array of a VTK XML file, not of " + spec);
    return make_procedural_volume(spec);
  }
  Volume volume = read_by_extension(spec, array);
  check_volume_geometry(volume, spec);
  return volume;
}

}  // namespace pvr
