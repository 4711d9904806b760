#include "pvr/core/error.hpp"
#include "pvr/io/header_lines.hpp"
#include "pvr/io/procedural_volume.hpp"
#include "pvr/io/volume_readers.hpp"

namespace pvr {

namespace {

Volume read_by_extension(const std::string& spec) {
  const auto dot = spec.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : to_lower(spec.substr(dot));
  if (ext == ".slc") return read_slc(spec);
  if (ext == ".nrrd" || ext == ".nhdr") return read_nrrd(spec);
  if (ext == ".mhd" || ext == ".mha") return read_metaimage(spec);
  if (ext == ".vtk") return read_vtk_structured_points(spec);
  throw input_error(spec, "unknown volume format '" + ext +
                              "', expected .slc, .nrrd, .nhdr, .mhd, .mha, .vtk or gen:blobs:SIZE");
}

}  // namespace

Volume read_volume(const std::string& spec) {
  if (spec.rfind("gen:", 0) == 0) return make_procedural_volume(spec);
  Volume volume = read_by_extension(spec);
  check_volume_geometry(volume, spec);
  return volume;
}

}  // namespace pvr
