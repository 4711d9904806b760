#include "pvr/irregular/mesh/vtk_xml_mesh.hpp"

#include <bit>
#include <filesystem>
#include <limits>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

#include "pvr/core/error.hpp"
#include "pvr/io/vtk_xml_file.hpp"
#include "pvr/irregular/mesh/cell_splitting.hpp"

namespace pvr {
namespace {

constexpr std::uint64_t kMaxPoints = std::uint64_t(1) << 31;

pugi::xml_node named_array(const VtkXmlFile& f, pugi::xml_node parent, const char* name) {
  for (pugi::xml_node a : parent.children("DataArray")) {
    if (std::string(a.attribute("Name").value()) == name) return a;
  }
  throw f.error(parent, std::string("no <DataArray Name=\"") + name + "\">");
}

std::uint64_t count_attribute(const VtkXmlFile& f, pugi::xml_node piece, const char* name) {
  const long long n = f.integers(piece, name, 1)[0];
  if (n < 0 || std::uint64_t(n) >= kMaxPoints)
    throw f.error(piece, std::string(name) + " " + std::to_string(n) + ", expected 0 to 2^31 - 1");
  return std::uint64_t(n);
}

std::vector<glm::dvec3> piece_points(const VtkXmlFile& f, pugi::xml_node piece) {
  const std::uint64_t n = count_attribute(f, piece, "NumberOfPoints");
  std::vector<glm::dvec3> positions;
  if (n == 0) return positions;
  const pugi::xml_node array = f.child(f.child(piece, "Points"), "DataArray");
  if (f.components(array) != 3)
    throw f.error(array, "points have " + std::to_string(f.components(array)) + " components, expected 3");
  std::vector<double> xyz;
  f.read_array(array, 3 * n, xyz);
  positions.resize(n);
  for (std::uint64_t i = 0; i < n; ++i) positions[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  return positions;
}

struct PositionKey {
  std::uint64_t x, y, z;
  bool operator==(const PositionKey&) const = default;
};
struct PositionHash {
  std::size_t operator()(const PositionKey& k) const {
    return std::size_t((k.x * 0x9E3779B97F4A7C15ull) ^ (k.y * 0xC2B2AE3D27D4EB4Full) ^ (k.z * 0x165667B19E3779F9ull));
  }
};
PositionKey key_of(const glm::dvec3& p) {
  // +0.0 and -0.0 are one position.
  return {std::bit_cast<std::uint64_t>(p.x + 0.0), std::bit_cast<std::uint64_t>(p.y + 0.0),
          std::bit_cast<std::uint64_t>(p.z + 0.0)};
}

// Gathers pieces into one mesh, a position shared by two pieces becoming one
// vertex (points repeated inside one piece stay apart: the file meant them so).
class MeshAssembler {
 public:
  void add_piece(const VtkXmlFile& f, pugi::xml_node piece, const std::string& array_name, const TetFilter& keep) {
    const std::vector<glm::dvec3> positions = piece_points(f, piece);
    const std::uint64_t n = positions.size();
    const std::uint64_t cells = count_attribute(f, piece, "NumberOfCells");
    std::vector<double> scalars;
    if (n > 0) f.read_array(f.scalar_array(f.child(piece, "PointData"), "DataArray", array_name), n, scalars);
    if (cells == 0) return;
    const pugi::xml_node cell_node = f.child(piece, "Cells");
    std::vector<std::int64_t> offsets, types, connectivity, ghosts;
    const pugi::xml_node offsets_array = named_array(f, cell_node, "offsets");
    f.read_array(offsets_array, cells, offsets);
    f.read_array(named_array(f, cell_node, "types"), cells, types);
    std::int64_t previous = 0;
    for (std::uint64_t c = 0; c < cells; ++c) {
      if (offsets[c] < previous) {
        throw f.error(offsets_array, "cell " + std::to_string(c) + " ends at " + std::to_string(offsets[c]) +
                                         ", before the previous cell's end " + std::to_string(previous));
      }
      previous = offsets[c];
    }
    const pugi::xml_node connectivity_array = named_array(f, cell_node, "connectivity");
    f.read_array(connectivity_array, std::uint64_t(offsets.back()), connectivity);
    if (const pugi::xml_node cell_data = piece.child("CellData")) {
      for (pugi::xml_node a : cell_data.children("DataArray")) {
        if (std::string(a.attribute("Name").value()) == "vtkGhostType") f.read_array(a, cells, ghosts);
      }
    }

    // This piece's points, as vertices of the whole mesh (made on first use, so unused points are left out).
    std::vector<std::int64_t> vertex(n, -1);
    const std::uint32_t this_piece = pieces_++;
    const auto vertex_of = [&](std::uint64_t p) -> std::uint32_t {
      if (vertex[p] >= 0) return std::uint32_t(vertex[p]);
      std::uint32_t v = std::uint32_t(mesh_.positions.size());
      const auto [it, added] = merged_.try_emplace(key_of(positions[p]), Merged{v, this_piece});
      if (!added && it->second.piece != this_piece) {
        v = it->second.vertex;
      } else {
        mesh_.positions.push_back(positions[p]), mesh_.scalars.push_back(scalars[p]);
      }
      if (mesh_.positions.size() >= kMaxPoints) throw input_error(f.path(), "more than 2^31 - 1 points");
      vertex[p] = v;
      return v;
    };
    std::vector<std::array<std::uint32_t, 4>> split;
    std::int64_t start = 0;
    for (std::uint64_t c = 0; c < cells; ++c) {
      const std::int64_t end = offsets[c], count = end - start;
      const int type = int(types[c]);
      const std::string cell = "cell " + std::to_string(c);
      if (!is_splittable_vtk_cell(type)) {
        throw f.error(named_array(f, cell_node, "types"),
                      cell + " is of VTK type " + std::to_string(types[c]) +
                          "; read are tetrahedra (10), voxels (11), hexahedra (12), wedges (13) and pyramids (14)");
      }
      if (count != vtk_cell_points(type)) {
        throw f.error(offsets_array, cell + " of VTK type " + std::to_string(type) + " lists " + std::to_string(count) +
                                         " points, expected " + std::to_string(vtk_cell_points(type)));
      }
      std::uint32_t ids[8];
      for (std::int64_t j = 0; j < count; ++j) {
        const std::int64_t p = connectivity[std::size_t(start + j)];
        if (p < 0 || std::uint64_t(p) >= n) {
          throw f.error(connectivity_array, cell + " uses point " + std::to_string(p) + " of " + std::to_string(n));
        }
        ids[j] = std::uint32_t(p);
      }
      start = end;
      if (!ghosts.empty() && (ghosts[c] & 1)) continue;  // vtkGhostType DUPLICATECELL: another piece owns it
      split.clear();
      mesh_.dropped_tets +=
          split_vtk_cell(type, std::span<const std::uint32_t>(ids, std::size_t(count)), positions, split);
      for (const auto& t : split) {
        if (keep && !keep({positions[t[0]], positions[t[1]], positions[t[2]], positions[t[3]]})) continue;
        mesh_.tets.push_back({vertex_of(t[0]), vertex_of(t[1]), vertex_of(t[2]), vertex_of(t[3])});
      }
    }
  }

  TetMesh finish(const std::string& path) {
    mesh_.description = path;
    finish_tet_mesh(mesh_, path);
    return std::move(mesh_);
  }

 private:
  struct Merged {
    std::uint32_t vertex, piece;  // the vertex, and the piece that made it
  };
  TetMesh mesh_;
  std::uint32_t pieces_ = 0;
  std::unordered_map<PositionKey, Merged, PositionHash> merged_;
};

std::vector<pugi::xml_node> pieces_of(const VtkXmlFile& f) {
  std::vector<pugi::xml_node> pieces;
  for (pugi::xml_node p : f.dataset().children("Piece")) pieces.push_back(p);
  if (pieces.empty()) throw f.error(f.dataset(), "no <Piece> element");
  return pieces;
}

}  // namespace

VtkMeshIndex read_vtk_mesh_index(const std::string& path, const std::string& array) {
  const VtkXmlFile f(path, {"UnstructuredGrid", "PUnstructuredGrid"});
  VtkMeshIndex index;
  index.path = path;
  if (f.type() == "PUnstructuredGrid") {
    index.array = f.scalar_array(f.child(f.dataset(), "PPointData"), "PDataArray", array).attribute("Name").value();
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    for (pugi::xml_node piece : f.dataset().children("Piece")) {
      index.files.push_back((dir / f.attribute(piece, "Source")).lexically_normal().string());
    }
    if (index.files.empty()) throw f.error(f.dataset(), "no <Piece> element");
  } else {
    const auto pieces = pieces_of(f);
    for (pugi::xml_node piece : pieces) {
      if (count_attribute(f, piece, "NumberOfPoints") > 0) {
        index.array = f.scalar_array(f.child(piece, "PointData"), "DataArray", array).attribute("Name").value();
        break;
      }
    }
    index.files.push_back(path);
  }
  return index;
}

TetMesh read_vtk_mesh_pieces(const VtkMeshIndex& index, const std::vector<int>& pieces, const TetFilter& keep,
                             PieceReads* reads) {
  MeshAssembler assembler;
  for (const int p : pieces) {
    const std::string& file = index.files.at(std::size_t(p));
    const VtkXmlFile f(file, {"UnstructuredGrid"});
    if (reads) reads->files.push_back(file), reads->bytes += f.file_bytes();
    for (pugi::xml_node piece : pieces_of(f)) assembler.add_piece(f, piece, index.array, keep);
  }
  return assembler.finish(index.path);
}

VtkMeshPoints read_vtk_mesh_points(const VtkMeshIndex& index, PieceReads* reads) {
  VtkMeshPoints out;
  std::unordered_set<PositionKey, PositionHash> seen;
  for (const std::string& file : index.files) {
    const VtkXmlFile f(file, {"UnstructuredGrid"});
    if (reads) reads->files.push_back(file), reads->bytes += f.file_bytes();
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
    for (pugi::xml_node piece : pieces_of(f)) {
      for (const glm::dvec3& p : piece_points(f, piece)) {
        lo = glm::min(lo, p), hi = glm::max(hi, p);
        if (seen.insert(key_of(p)).second) out.distinct.push_back(p);
      }
    }
    out.piece_boxes.emplace_back(lo, hi);
  }
  return out;
}

TetMesh read_vtk_mesh(const std::string& path, const std::string& array) {
  const VtkMeshIndex index = read_vtk_mesh_index(path, array);
  std::vector<int> all(index.files.size());
  std::iota(all.begin(), all.end(), 0);
  return read_vtk_mesh_pieces(index, all);
}

}  // namespace pvr
