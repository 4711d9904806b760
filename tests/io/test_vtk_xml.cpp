// VTK XML readers (.vti .pvti .vtu .pvtu): files VTK 9.7.1 wrote (tests/data/vtk_xml,
// made by make_files.py there) against the legacy files VTK wrote of the same
// data; neghip and tetraMesh.vtk in every encoding through the tests' own writer;
// and each kind of broken file with its message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pvr/io/image_io.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/io/vtk_xml_image.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "pvr/irregular/mesh/vtk_xml_mesh.hpp"
#include "test_support.hpp"
#include "vtk_xml_writer.hpp"

namespace pvr {
namespace {

using test::expect_input_error;
using test::TempDir;
using test::VtkXmlWriteOptions;
using Format = VtkXmlWriteOptions::Format;

std::string vtk_file(const std::string& name) { return std::string(PVR_SOURCE_DIR) + "/tests/data/vtk_xml/" + name; }

void expect_same_volume(const Volume& a, const Volume& b, const std::string& what) {
  ASSERT_EQ(a.dims, b.dims) << what;
  EXPECT_EQ(a.spacing, b.spacing) << what;
  ASSERT_EQ(a.voxel_count(), b.voxel_count()) << what;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.voxel_count(); ++i) differ += a.value(i) != b.value(i);
  EXPECT_EQ(differ, 0u) << what;
}

// The same mesh up to vertex numbering: every tetrahedron's positions and scalars.
void expect_same_mesh(const TetMesh& a, const TetMesh& b, const std::string& what) {
  ASSERT_EQ(a.tets.size(), b.tets.size()) << what;
  EXPECT_EQ(a.positions.size(), b.positions.size()) << what;
  EXPECT_EQ(a.external_faces, b.external_faces) << what;
  EXPECT_EQ(a.components, b.components) << what;
  const auto key = [](const TetMesh& m, std::size_t t) {
    std::array<std::array<double, 4>, 4> k;
    for (int i = 0; i < 4; ++i) {
      const auto v = m.tets[t][std::size_t(i)];
      k[std::size_t(i)] = {m.positions[v].x, m.positions[v].y, m.positions[v].z, m.scalars[v]};
    }
    std::sort(k.begin(), k.end());
    return k;
  };
  std::vector<std::array<std::array<double, 4>, 4>> ka, kb;
  for (std::size_t t = 0; t < a.tets.size(); ++t) ka.push_back(key(a, t)), kb.push_back(key(b, t));
  std::sort(ka.begin(), ka.end());
  std::sort(kb.begin(), kb.end());
  EXPECT_TRUE(ka == kb) << what << ": the tetrahedra differ";
}

// Renders with the pvr program, returning the image.
Image render(const std::string& dataset, const std::string& tf, const std::string& out, const std::string& extra = "") {
  const auto r = test::run_command(std::string(PVR_EXECUTABLE) + " render " + dataset + " --tf '" + tf +
                                   "' --size 96x80 --quiet --out " + out + " " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return read_image(out);
}

std::vector<VtkXmlWriteOptions> every_encoding() {
  std::vector<VtkXmlWriteOptions> all;
  for (Format f : {Format::Ascii, Format::Binary, Format::Appended}) {
    for (bool zlib : {false, true}) {
      if (f == Format::Ascii && zlib) continue;
      VtkXmlWriteOptions o;
      o.format = f, o.zlib = zlib;
      all.push_back(o);
    }
  }
  VtkXmlWriteOptions o;
  o.appended_base64 = true, o.zlib = true, o.header64 = true;
  all.push_back(o);
  o = {};
  o.big_endian = true, o.header64 = true;
  all.push_back(o);
  o.zlib = true, o.format = Format::Binary;
  all.push_back(o);
  o = {};
  o.appended_base64 = true;
  all.push_back(o);
  return all;
}

TEST(VtkXmlImage, FilesVtkWroteReadAsItsLegacyFile) {
  const Volume legacy = read_volume(vtk_file("blob.vtk"));
  for (const char* name : {"blob_ascii.vti", "blob_binary.vti", "blob_binary_zlib.vti", "blob_appended.vti",
                           "blob_appended_zlib64.vti", "blob_appended_base64.vti", "blob_bigendian_zlib.vti"}) {
    expect_same_volume(read_volume(vtk_file(name)), legacy, name);
  }
  expect_same_volume(read_volume(vtk_file("wavelet4.pvti")), read_volume(vtk_file("wavelet_image.vtk")),
                     "wavelet4.pvti");
}

TEST(VtkXmlImage, ArrayChoice) {
  // Default: the active scalars (density), not the first array (gradient, 3 components).
  EXPECT_EQ(read_volume(vtk_file("blob_appended.vti")).max_value, read_volume(vtk_file("blob.vtk")).max_value);
  const Volume ramp = read_volume(vtk_file("blob_binary_zlib.vti"), "ramp");
  EXPECT_EQ(ramp.at(3, 2, 1), float((3 * 7 + 2 * 3 + 1 * 11) % 256));
  EXPECT_EQ(ramp.type, VoxelType::UInt8);  // kept as stored
  EXPECT_EQ(read_volume(vtk_file("blob_binary_zlib.vti")).type, VoxelType::Float32);
  expect_input_error([] { read_volume(vtk_file("blob_appended.vti"), "gradient"); },
                     {"blob_appended.vti", "Name=\"gradient\"", "3 components"});
  expect_input_error([] { read_volume(vtk_file("blob_appended.vti"), "pressure"); },
                     {"blob_appended.vti", "no point-data array \"pressure\"", "density"});
  expect_input_error([] { read_volume(vtk_file("blob.vtk"), "ramp"); }, {"blob.vtk", "--array"});
}

TEST(VtkXmlImage, NeghipInEveryEncodingRendersAsTheSlc) {
  TempDir dir;
  const std::string slc = test::shared_data("volumes/neghip.slc");
  const Volume neghip = read_volume(slc);
  const std::string tf = std::string(PVR_SOURCE_DIR) + "/data/tf/neghip.tf";
  for (const auto& o : every_encoding()) {
    const std::string file = dir.file("neghip_" + o.name() + ".vti");
    test::write_vti(file, neghip, o);
    expect_same_volume(read_volume(file), neghip, file);
  }
  VtkXmlWriteOptions zlib;
  zlib.zlib = true;
  test::write_pvti(dir.file("neghip4.pvti"), neghip, zlib, {2, 2, 1});
  expect_same_volume(read_volume(dir.file("neghip4.pvti")), neghip, "neghip4.pvti");
  // The image itself, rendered by the program from each kind of file.
  const Image reference = render(slc, tf, dir.file("slc.png"));
  for (const char* name : {"neghip_ascii.vti", "neghip_appended_zlib.vti", "neghip4.pvti"}) {
    const ImageDifference d = compare_rgb8(render(dir.file(name), tf, dir.file(std::string(name) + ".png")), reference);
    EXPECT_EQ(d.max_abs, 0.0) << name;
  }
}

TEST(VtkXmlImage, DirectionPermutesAndFlipsTheAxes) {
  TempDir dir;
  Volume v;
  allocate_volume(v, {4, 3, 2}, "test");
  v.spacing = {1.0, 2.0, 3.0};
  for (std::size_t i = 0; i < v.values.size(); ++i) v.values[i] = float(i);
  // World x runs along file y reversed, world y along file x, world z along file z.
  test::write_vti(dir.file("d.vti"), v, {}, {}, "0 -1 0 1 0 0 0 0 1");
  const Volume w = read_volume(dir.file("d.vti"));
  ASSERT_EQ(w.dims, glm::ivec3(3, 4, 2));
  EXPECT_EQ(w.spacing, glm::dvec3(2.0, 1.0, 3.0));
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 3; ++x) EXPECT_EQ(w.at(x, y, z), v.at(y, 2 - x, z));
  test::write_vti(dir.file("r.vti"), v, {}, {}, "0.8 -0.6 0 0.6 0.8 0 0 0 1");
  expect_input_error([&] { read_volume(dir.file("r.vti")); },
                     {"r.vti", "<ImageData>", "Direction", "not a permutation"});
}

TEST(VtkXmlImage, BlockReadsOnlyTheOverlappingPieces) {
  TempDir dir;
  const Volume neghip = read_volume(test::shared_data("volumes/neghip.slc"));
  test::write_pvti(dir.file("n.pvti"), neghip, {}, {2, 2, 1});
  const VtkImageIndex index = read_vtk_image_index(dir.file("n.pvti"), "");
  ASSERT_EQ(index.pieces.size(), 4u);
  PieceReads reads;
  // Piece 0 holds x, y in 0..32: a block inside it reads it alone.
  const Volume block = read_vtk_image_block(index, {2, 3, 0}, {20, 30, 65}, &reads);
  ASSERT_EQ(reads.files.size(), 1u);
  EXPECT_EQ(std::filesystem::path(reads.files[0]).filename(), "n_0.vti");
  for (int z = 0; z <= 65; z += 5)
    for (int y = 3; y <= 30; y += 3)
      for (int x = 2; x <= 20; x += 3) EXPECT_EQ(block.at(x - 2, y - 3, z), neghip.at(x, y, z));
  reads = {};
  read_vtk_image_block(index, {30, 30, 0}, {34, 34, 3}, &reads);  // across all four
  EXPECT_EQ(reads.files.size(), 4u);
}

TEST(VtkXmlMesh, FilesVtkWroteReadAsItsLegacyFile) {
  const TetMesh cells = read_tet_mesh(vtk_file("cells.vtk"));
  EXPECT_GT(cells.tets.size(), 60u);
  for (const char* name : {"cells_ascii.vtu", "cells_binary_zlib.vtu", "cells_appended.vtu"}) {
    expect_same_mesh(read_tet_mesh(vtk_file(name)), cells, name);
  }
  const TetMesh wavelet = read_tet_mesh(vtk_file("wavelet.vtk"));
  expect_same_mesh(read_tet_mesh(vtk_file("wavelet.vtu")), wavelet, "wavelet.vtu");
  // Three pieces with a layer of ghost cells: the ghosts are left out, shared points merged.
  expect_same_mesh(read_tet_mesh(vtk_file("wavelet3.pvtu")), wavelet, "wavelet3.pvtu");
}

TEST(VtkXmlMesh, TetraMeshInEveryEncodingRendersAsTheLegacyFile) {
  TempDir dir;
  const std::string legacy = test::shared_data("tets/tetraMesh.vtk");
  const TetMesh mesh = read_tet_mesh(legacy);
  for (const auto& o : every_encoding()) {
    const std::string file = dir.file("t_" + o.name() + ".vtu");
    test::write_vtu(file, mesh, o);
    expect_same_mesh(read_tet_mesh(file), mesh, file);
  }
  VtkXmlWriteOptions zlib;
  zlib.zlib = true;
  test::write_pvtu(dir.file("t3.pvtu"), mesh, zlib, 3);
  expect_same_mesh(read_tet_mesh(dir.file("t3.pvtu")), mesh, "t3.pvtu");
  const std::string tf = "{0 0 0 1 0.2} {2 0 1 0 0.5} {4 1 0 0 0.9}";
  const Image reference = render(legacy, tf, dir.file("legacy.png"));
  for (const char* name : {"t_ascii.vtu", "t_binary_zlib.vtu", "t3.pvtu"}) {
    const ImageDifference d = compare_rgb8(render(dir.file(name), tf, dir.file(std::string(name) + ".png")), reference);
    EXPECT_LE(d.max_abs, 1.0 / 255 + 1e-9) << name;  // the same tetrahedra, perhaps in another order
  }
}

// A copy of `file` with its first `find` replaced by `replace`.
std::string edited(const TempDir& dir, const std::string& file, const std::string& name, const std::string& find,
                   const std::string& replace) {
  std::ifstream in(file, std::ios::binary);
  std::string s((std::istreambuf_iterator<char>(in)), {});
  const auto at = s.find(find);
  EXPECT_NE(at, std::string::npos) << find;
  if (at != std::string::npos) s.replace(at, find.size(), replace);
  return dir.write(name, s);
}

std::string truncated(const TempDir& dir, const std::string& file, const std::string& name, std::size_t keep) {
  std::ifstream in(file, std::ios::binary);
  std::string s((std::istreambuf_iterator<char>(in)), {});
  return dir.write(name, s.substr(0, keep));
}

TEST(VtkXmlErrors, EachNamesTheFileAndTheElement) {
  TempDir dir;
  Volume v;
  allocate_volume(v, {20, 10, 6}, "test");
  for (std::size_t i = 0; i < v.values.size(); ++i) v.values[i] = float(i % 17);
  VtkXmlWriteOptions raw, zlib, b64;
  zlib.zlib = true;
  b64.format = Format::Binary;
  test::write_vti(dir.file("raw.vti"), v, raw);
  test::write_vti(dir.file("zlib.vti"), v, zlib);
  test::write_vti(dir.file("b64.vti"), v, b64);
  const auto size = std::filesystem::file_size(dir.file("raw.vti"));

  const std::string t = truncated(dir, dir.file("raw.vti"), "short.vti", size - 900);
  expect_input_error([&] { read_volume(t); }, {"short.vti", "Name=\"scalars\"", "truncated"});
  const std::string bad64 =
      edited(dir, dir.file("b64.vti"), "bad64.vti", "format=\"binary\">", "format=\"binary\">AA*A");
  expect_input_error([&] { read_volume(bad64); }, {"bad64.vti", "Name=\"scalars\"", "bad base64"});
  // A compressed block whose bytes were damaged does not inflate to its stated size.
  {
    std::ifstream in(dir.file("zlib.vti"), std::ios::binary);
    std::string s((std::istreambuf_iterator<char>(in)), {});
    const auto data = s.find(">\n_") + 3 + 4 * 6;
    for (std::size_t i = data + 10; i < data + 40; ++i) s[i] = char(0x55);
    dir.write("damaged.vti", s);
  }
  expect_input_error([&] { read_volume(dir.file("damaged.vti")); },
                     {"damaged.vti", "Name=\"scalars\"", "does not inflate"});
  // The extent claims more points than the array holds.
  const std::string longer =
      edited(dir, edited(dir, dir.file("raw.vti"), "l1.vti", "WholeExtent=\"0 19", "WholeExtent=\"0 29"), "longer.vti",
             "Piece Extent=\"0 19", "Piece Extent=\"0 29");
  expect_input_error([&] { read_volume(longer); }, {"longer.vti", "Name=\"scalars\"", "states 4800 bytes", "7200"});
  // A huge extent in a small file is refused before anything is allocated.
  const std::string huge = edited(
      dir,
      edited(dir, dir.file("zlib.vti"), "h1.vti", "WholeExtent=\"0 19 0 9 0 5", "WholeExtent=\"0 99999 0 99999 0 5"),
      "huge.vti", "Piece Extent=\"0 19 0 9 0 5", "Piece Extent=\"0 99999 0 99999 0 5");
  expect_input_error([&] { read_volume(huge); }, {"huge.vti", "60000000000 points cannot be held"});
  const std::string lz4 = edited(dir, dir.file("zlib.vti"), "lz4.vti", "vtkZLibDataCompressor", "vtkLZ4DataCompressor");
  expect_input_error([&] { read_volume(lz4); }, {"lz4.vti", "<VTKFile>", "vtkLZ4DataCompressor"});
  const std::string xml = edited(dir, dir.file("raw.vti"), "xml.vti", "<PointData", "<PointData <");
  expect_input_error([&] { read_volume(xml); }, {"xml.vti", "offset", "XML"});
  const std::string wrong = edited(dir, dir.file("raw.vti"), "wrong.vti", "type=\"ImageData\"", "type=\"PolyData\"");
  expect_input_error([&] { read_volume(wrong); }, {"wrong.vti", "PolyData", "ImageData"});
  const std::string nan = dir.file("nan.vti");
  v.values[7] = std::numeric_limits<float>::quiet_NaN();
  test::write_vti(nan, v, raw);
  expect_input_error([&] { read_volume(nan); }, {"nan.vti", "Name=\"scalars\"", "value 7"});

  // A .pvti naming a piece file that is not there.
  test::write_pvti(dir.file("p.pvti"), read_volume(dir.file("raw.vti")), raw, {2, 1, 1});
  std::filesystem::remove(dir.file("p_1.vti"));
  expect_input_error([&] { read_volume(dir.file("p.pvti")); }, {"p_1.vti", "cannot open"});
}

TEST(VtkXmlErrors, MeshesNameTheFileAndTheElement) {
  TempDir dir;
  const TetMesh mesh = read_tet_mesh(test::shared_data("tets/tetraMesh.vtk"));
  VtkXmlWriteOptions ascii;
  ascii.format = Format::Ascii;
  test::write_vtu(dir.file("a.vtu"), mesh, ascii);
  const std::string points =
      edited(dir, dir.file("a.vtu"), "points.vtu", "NumberOfPoints=\"", "NumberOfPoints=\"2000000");
  expect_input_error([&] { read_tet_mesh(points); }, {"points.vtu", "<DataArray", "truncated"});
  const std::string type =
      edited(dir, dir.file("a.vtu"), "type.vtu", "Name=\"types\" NumberOfComponents=\"1\" format=\"ascii\">10",
             "Name=\"types\" NumberOfComponents=\"1\" format=\"ascii\">42");
  expect_input_error([&] { read_tet_mesh(type); }, {"type.vtu", "Name=\"types\"", "cell 0 is of VTK type 42"});
  const std::string index =
      edited(dir, dir.file("a.vtu"), "index.vtu", "Name=\"connectivity\" NumberOfComponents=\"1\" format=\"ascii\">0",
             "Name=\"connectivity\" NumberOfComponents=\"1\" format=\"ascii\">900");
  expect_input_error([&] { read_tet_mesh(index); }, {"index.vtu", "Name=\"connectivity\"", "uses point 900"});
  const std::string offsets =
      edited(dir, dir.file("a.vtu"), "offsets.vtu", "Name=\"offsets\" NumberOfComponents=\"1\" format=\"ascii\">4",
             "Name=\"offsets\" NumberOfComponents=\"1\" format=\"ascii\">5");
  expect_input_error([&] { read_tet_mesh(offsets); }, {"offsets.vtu", "Name=\"offsets\"", "lists 5 points"});
  const std::string missing = edited(dir, dir.file("a.vtu"), "missing.vtu", "Name=\"offsets\"", "Name=\"offs\"");
  expect_input_error([&] { read_tet_mesh(missing); }, {"missing.vtu", "<Cells>", "offsets"});
  expect_input_error([&] { read_tet_mesh(dir.file("a.vtu"), "pressure"); },
                     {"a.vtu", "<PointData>", "pressure", "scalars"});
}

}  // namespace
}  // namespace pvr
