// .pvti and .pvtu read in place under mpirun: the image equals the single file's,
// and each rendering rank read exactly the pieces its part needs (from --stats).
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "mpi_test_support.hpp"
#include "pvr/io/image_io.hpp"
#include "pvr/io/json_file.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/io/vtk_xml_image.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "pvr/irregular/mesh/vtk_xml_mesh.hpp"
#include "test_support.hpp"
#include "vtk_xml_writer.hpp"

namespace pvr {
namespace {

using test::TempDir;

nlohmann::json read_stats(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::set<std::string> names(const nlohmann::json& files) {
  std::set<std::string> out;
  for (const auto& f : files) out.insert(std::filesystem::path(f.get<std::string>()).filename().string());
  return out;
}

void expect_same_image(const std::string& a, const std::string& b, double max_abs) {
  const ImageDifference d = compare_rgb8(read_image(a), read_image(b));
  EXPECT_LE(d.max_abs, max_abs) << a << " vs " << b << " rms " << d.rms;
}

TEST(PiecesInPlace, PvtiOfFourPiecesRendersAsTheWholeFile) {
  TempDir dir;
  const std::string slc = test::shared_data("volumes/neghip.slc");
  const Volume neghip = read_volume(slc);
  test::VtkXmlWriteOptions zlib;
  zlib.zlib = true;
  test::write_pvti(dir.file("n.pvti"), neghip, zlib, {4, 1, 1});  // slabs along x
  const std::string tf = std::string(PVR_SOURCE_DIR) + "/data/tf/neghip.tf";
  const std::string common = " --tf " + tf + " --size 128x128 --rotate 0,1,0 0,90:2 --quiet";
  for (const std::string balance : {"content", "naive"}) {
    SCOPED_TRACE(balance);
    const auto whole =
        test::run_mpi_pvr(5, "render " + slc + common + " --balance " + balance + " --out " + dir.file("whole_%d.png"));
    ASSERT_EQ(whole.exit_code, 0) << whole.output;
    const auto pieces =
        test::run_mpi_pvr(5, "render " + dir.file("n.pvti") + common + " --balance " + balance + " --out " +
                                 dir.file("pieces_%d.png") + " --stats " + dir.file("s.json"));
    ASSERT_EQ(pieces.exit_code, 0) << pieces.output;
    for (int f = 0; f < 2; ++f)
      expect_same_image(dir.file("pieces_" + std::to_string(f) + ".png"),
                        dir.file("whole_" + std::to_string(f) + ".png"), 0.0);

    const nlohmann::json stats = read_stats(dir.file("s.json"));
    const VtkImageIndex index = read_vtk_image_index(dir.file("n.pvti"), "");
    // The data-reading rank: the index alone for the equal-volume cut, every piece for the content balance.
    ASSERT_TRUE(stats.contains("data_reads"));
    EXPECT_EQ(stats["data_reads"]["pieces_read"].size(), balance == "naive" ? 0u : 4u);
    int renderers = 0, fewer = 0;
    for (const auto& rank : stats["ranks"]) {
      if (rank["role"] != "render") continue;
      ++renderers;
      const auto& content = rank["leaf_content"];
      const glm::ivec3 lo(content["block"][0][0], content["block"][0][1], content["block"][0][2]);
      const glm::ivec3 hi(content["block"][1][0], content["block"][1][1], content["block"][1][2]);
      std::set<std::string> needed;
      for (const VtkImagePiece& p : index.pieces) {
        glm::ivec3 plo, phi;
        index.piece_box(p, plo, phi);
        if (glm::all(glm::lessThanEqual(plo, hi)) && glm::all(glm::lessThanEqual(lo, phi))) {
          needed.insert(std::filesystem::path(p.file).filename().string());
        }
      }
      EXPECT_EQ(names(content["pieces_read"]), needed) << "rank " << rank["rank"];
      fewer += needed.size() < index.pieces.size();
    }
    EXPECT_EQ(renderers, 2);
    EXPECT_EQ(fewer, 2) << "each rank's block reaches only some of the slabs";
  }
}

TEST(PiecesInPlace, PvtuOfThreePiecesRendersAsTheWholeFile) {
  TempDir dir;
  // The Blunt Fin's grid, coarsened, as three slabs with a layer of ghost cells.
  const TetMesh fin = read_plot3d(test::shared_data("plot3d/bluntfinxyz.bin"),
                                  test::shared_data("plot3d/bluntfinq.bin"), "density", nullptr, 2);
  test::VtkXmlWriteOptions zlib;
  zlib.zlib = true;
  test::write_vtu(dir.file("fin.vtu"), fin, zlib);
  test::write_pvtu(dir.file("fin3.pvtu"), fin, zlib, 3);
  const std::string tf_list = "{0.2 0 0 1 0} {0.6 0 1 0 0.4} {1.0 1 1 0 0.8} {2.0 1 0 0 1}";
  const std::string common = " --tf '" + tf_list + "' --size 160x100 --quiet";
  const auto whole = test::run_mpi_pvr(5, "render " + dir.file("fin.vtu") + common + " --out " + dir.file("whole.png"));
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const auto pieces = test::run_mpi_pvr(5, "render " + dir.file("fin3.pvtu") + common + " --out " +
                                               dir.file("pieces.png") + " --stats " + dir.file("s.json"));
  ASSERT_EQ(pieces.exit_code, 0) << pieces.output;
  expect_same_image(dir.file("pieces.png"), dir.file("whole.png"), 1.0 / 255 + 1e-9);

  const nlohmann::json stats = read_stats(dir.file("s.json"));
  const VtkMeshIndex index = read_vtk_mesh_index(dir.file("fin3.pvtu"), "");
  const auto boxes = read_vtk_mesh_points(index).piece_boxes;
  std::size_t tets = 0;
  int fewer = 0;
  for (const auto& rank : stats["ranks"]) {
    if (rank["role"] != "render") continue;
    const auto& content = rank["leaf_content"];
    tets += content["tetrahedra"].get<std::size_t>();
    const glm::dvec3 lo(content["box"][0][0], content["box"][0][1], content["box"][0][2]);
    const glm::dvec3 hi(content["box"][1][0], content["box"][1][1], content["box"][1][2]);
    std::set<std::string> needed;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      if (glm::all(glm::lessThanEqual(boxes[i].first, hi)) && glm::all(glm::lessThanEqual(lo, boxes[i].second))) {
        needed.insert(std::filesystem::path(index.files[i]).filename().string());
      }
    }
    EXPECT_EQ(names(content["pieces_read"]), needed) << "rank " << rank["rank"];
    fewer += needed.size() < index.files.size();
  }
  EXPECT_EQ(tets, fin.tets.size()) << "every tetrahedron rendered once, ghosts left out";
  EXPECT_GE(fewer, 1) << "some rank reads fewer than all the pieces";
  // --balance work needs the whole mesh on one rank: refused, with the way out.
  const auto work =
      test::run_mpi_pvr(5, "render " + dir.file("fin3.pvtu") + common + " --balance work --out " + dir.file("w.png"));
  EXPECT_EQ(work.exit_code, 2) << work.output;
  EXPECT_NE(work.output.find("--balance vertices"), std::string::npos) << work.output;
}

}  // namespace
}  // namespace pvr
