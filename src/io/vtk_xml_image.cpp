#include "pvr/io/vtk_xml_image.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "pvr/core/error.hpp"
#include "pvr/core/file_names.hpp"
#include "pvr/core/strings.hpp"
#include "pvr/io/vtk_xml_file.hpp"

namespace pvr {
namespace {

VtkExtent read_extent(const VtkXmlFile& f, pugi::xml_node node, const char* name) {
  const auto v = f.integers(node, name, 6);
  VtkExtent e{};
  for (int i = 0; i < 6; ++i) e[std::size_t(i)] = v[std::size_t(i)];
  for (int a = 0; a < 3; ++a) {
    if (e[2 * a] > e[2 * a + 1])
      throw f.error(node, std::string(name) + ": axis " + std::to_string(a) + " runs from " + std::to_string(e[2 * a]) +
                              " down to " + std::to_string(e[2 * a + 1]));
    if (e[2 * a + 1] - e[2 * a] >= (1ll << 30))
      throw f.error(node, std::string(name) + ": more than 2^30 points along an axis");
  }
  return e;
}

bool inside(const VtkExtent& inner, const VtkExtent& outer) {
  for (int a = 0; a < 3; ++a) {
    if (inner[2 * a] < outer[2 * a] || inner[2 * a + 1] > outer[2 * a + 1]) return false;
  }
  return true;
}

std::string extent_text(const VtkExtent& e) {
  std::string s;
  for (long long v : e) s += (s.empty() ? "" : " ") + std::to_string(v);
  return s;
}

// The Direction attribute as a signed permutation of the axes (row-major: world = D * index).
void read_direction(const VtkXmlFile& f, pugi::xml_node node, VtkImageIndex& index) {
  if (!node.attribute("Direction")) return;
  const auto d = f.reals(node, "Direction", 9);
  std::array<bool, 3> used{};
  for (int a = 0; a < 3; ++a) {
    int found = -1;
    for (int j = 0; j < 3; ++j) {
      const double v = d[std::size_t(3 * a + j)];
      if (std::abs(std::abs(v) - 1.0) < 1e-9) {
        if (found >= 0) found = 3;  // two unit entries in one row
        else found = j;
      } else if (std::abs(v) > 1e-9) {
        found = 3;
      }
    }
    if (found < 0 || found > 2 || used[std::size_t(found)]) {
      throw f.error(node, "Direction=\"" + f.attribute(node, "Direction") +
                              "\" is not a permutation of the axes: PVR renders axis-aligned grids (reorient with "
                              "ParaView's Transform first)");
    }
    used[std::size_t(found)] = true;
    index.axis[std::size_t(a)] = found;
    index.flip[std::size_t(a)] = d[std::size_t(3 * a + found)] < 0;
  }
}

}  // namespace

glm::ivec3 VtkImageIndex::dims() const {
  glm::ivec3 d;
  for (int a = 0; a < 3; ++a) {
    const int j = axis[std::size_t(a)];
    d[a] = int(whole_extent[std::size_t(2 * j + 1)] - whole_extent[std::size_t(2 * j)] + 1);
  }
  return d;
}

glm::dvec3 VtkImageIndex::world_spacing() const { return {spacing[axis[0]], spacing[axis[1]], spacing[axis[2]]}; }

void VtkImageIndex::piece_box(const VtkImagePiece& piece, glm::ivec3& lo, glm::ivec3& hi) const {
  const glm::ivec3 d = dims();
  for (int a = 0; a < 3; ++a) {
    const std::size_t j = std::size_t(axis[std::size_t(a)]);
    const int p0 = int(piece.extent[2 * j] - whole_extent[2 * j]),
              p1 = int(piece.extent[2 * j + 1] - whole_extent[2 * j]);
    lo[a] = flip[std::size_t(a)] ? d[a] - 1 - p1 : p0;
    hi[a] = flip[std::size_t(a)] ? d[a] - 1 - p0 : p1;
  }
}

namespace {

VtkImageIndex index_of(const VtkXmlFile& f, const std::string& array) {
  const std::string& path = f.path();
  VtkImageIndex index;
  index.path = path;
  const pugi::xml_node image = f.dataset();
  index.whole_extent = read_extent(f, image, "WholeExtent");
  if (image.attribute("Spacing")) {
    const auto s = f.reals(image, "Spacing", 3);
    index.spacing = {s[0], s[1], s[2]};
  }
  read_direction(f, image, index);
  const bool parallel = f.type() == "PImageData";
  if (parallel) {
    const pugi::xml_node point_data = f.child(image, "PPointData");
    index.array = f.scalar_array(point_data, "PDataArray", array).attribute("Name").value();
  }
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  int in_file = 0;
  for (pugi::xml_node piece : image.children("Piece")) {
    VtkImagePiece p;
    p.extent = read_extent(f, piece, "Extent");
    if (!inside(p.extent, index.whole_extent)) {
      throw f.error(piece,
                    "Extent " + extent_text(p.extent) + " lies outside WholeExtent " + extent_text(index.whole_extent));
    }
    if (parallel) {
      const std::string source = f.attribute(piece, "Source");
      p.file = (dir / source).lexically_normal().string();
    } else {
      p.file = path;
      p.piece_in_file = in_file++;
      if (index.array.empty())
        index.array = f.scalar_array(f.child(piece, "PointData"), "DataArray", array).attribute("Name").value();
    }
    index.pieces.push_back(std::move(p));
  }
  if (index.pieces.empty()) throw f.error(image, "no <Piece> element");
  return index;
}

// read_vtk_image_block, with the index's own file already open when it holds the pieces (a .vti).
Volume read_block(const VtkImageIndex& index, glm::ivec3 lo, glm::ivec3 hi, PieceReads* reads, int only_piece,
                  const VtkXmlFile* open_index) {
  // Pieces overlapping the block, grouped by the file that holds them: each file is read once.
  std::map<std::string, std::vector<const VtkImagePiece*>> by_file;
  for (const VtkImagePiece& piece : index.pieces) {
    if (only_piece >= 0 && &piece != &index.pieces.at(std::size_t(only_piece))) continue;
    glm::ivec3 plo, phi;
    index.piece_box(piece, plo, phi);
    if (glm::any(glm::lessThan(phi, lo)) || glm::any(glm::greaterThan(plo, hi))) continue;
    by_file[piece.file].push_back(&piece);
  }
  // Before allocating: the files must be able to hold the block's points, at a
  // byte a point and zlib's largest ratio (about 1032:1).
  std::uint64_t file_bytes = 0;
  for (const auto& [file, pieces] : by_file) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(file, ec);
    if (ec) throw input_error(file, "cannot open file (a piece of " + index.path + ")");
    file_bytes += size;
  }
  const glm::dvec3 n = glm::dvec3(hi - lo + 1);
  if (n.x * n.y * n.z > double(file_bytes) * 1100.0) {
    throw input_error(index.path, "an extent of " + std::to_string(std::uint64_t(n.x * n.y * n.z)) +
                                      " points cannot be held in " + std::to_string(file_bytes) +
                                      " bytes of files: the extents are wrong or the files truncated");
  }
  Volume block;
  allocate_volume(block, hi - lo + 1, index.path);
  block.spacing = index.world_spacing();
  block.description = index.path;
  const glm::ivec3 dims = index.dims();
  const bool several = only_piece < 0 && index.pieces.size() > 1;
  std::vector<std::uint8_t> covered(several ? block.voxel_count() : 0);
  std::size_t covered_count = 0;
  std::optional<std::string> stored_type;  // the pieces' DataArray type, when they agree
  for (const auto& [file, pieces] : by_file) {
    std::optional<VtkXmlFile> opened;
    if (!open_index || file != open_index->path()) opened.emplace(file, std::vector<std::string>{"ImageData"});
    const VtkXmlFile& f = opened ? *opened : *open_index;
    if (reads) reads->files.push_back(file), reads->bytes += f.file_bytes();
    const bool from_index = file != index.path;
    if (from_index) {
      const VtkExtent whole = read_extent(f, f.dataset(), "WholeExtent");
      if (!inside(whole, index.whole_extent)) {
        throw f.error(f.dataset(), "WholeExtent " + extent_text(whole) + " lies outside the index's " +
                                       extent_text(index.whole_extent) + " (" + index.path + ")");
      }
    }
    std::vector<pugi::xml_node> nodes;
    for (pugi::xml_node piece : f.dataset().children("Piece")) nodes.push_back(piece);
    for (const VtkImagePiece* piece : pieces) {
      // A piece file holds one <Piece> whose Extent the index gave; a .vti's pieces are numbered.
      pugi::xml_node node;
      if (from_index) {
        for (pugi::xml_node n : nodes) {
          if (read_extent(f, n, "Extent") == piece->extent) node = n;
        }
        if (!node)
          throw f.error(f.dataset(),
                        "no <Piece Extent=\"" + extent_text(piece->extent) + "\">, which " + index.path + " lists");
      } else {
        node = nodes.at(std::size_t(piece->piece_in_file));
      }
      const pugi::xml_node array = f.scalar_array(f.child(node, "PointData"), "DataArray", index.array);
      const std::string type = array.attribute("type").as_string();
      if (!stored_type) stored_type = type;
      else if (*stored_type != type) stored_type = "mixed";
      const VtkExtent& e = piece->extent;
      const glm::ivec3 n(int(e[1] - e[0] + 1), int(e[3] - e[2] + 1), int(e[5] - e[4] + 1));
      std::vector<float> values;
      f.read_array(array, std::uint64_t(n.x) * std::uint64_t(n.y) * std::uint64_t(n.z), values);
      glm::ivec3 plo, phi;
      index.piece_box(*piece, plo, phi);
      const glm::ivec3 from = glm::max(plo, lo), to = glm::min(phi, hi);
      // World index w on axis a is file index (relative to the piece) along axis[a], maybe reversed.
      const auto file_index = [&](glm::ivec3 w) {
        glm::ivec3 q;
        for (int a = 0; a < 3; ++a) {
          const int j = index.axis[std::size_t(a)];
          const int rel = index.flip[std::size_t(a)] ? dims[a] - 1 - w[a] : w[a];
          q[j] = rel - int(e[std::size_t(2 * j)] - index.whole_extent[std::size_t(2 * j)]);
        }
        return (std::size_t(q.z) * std::size_t(n.y) + std::size_t(q.y)) * std::size_t(n.x) + std::size_t(q.x);
      };
      // Without a Direction the file's rows are the block's: copy them whole.
      const bool same_axes =
          index.axis == std::array<int, 3>{0, 1, 2} && index.flip == std::array<bool, 3>{false, false, false};
      for (int z = from.z; z <= to.z; ++z) {
        for (int y = from.y; y <= to.y; ++y) {
          const std::size_t row = block.index(from.x - lo.x, y - lo.y, z - lo.z);
          if (same_axes) {
            const float* src = &values[file_index({from.x, y, z})];
            std::copy(src, src + (to.x - from.x + 1), &block.values[row]);
          } else {
            for (int x = from.x; x <= to.x; ++x)
              block.values[row + std::size_t(x - from.x)] = values[file_index({x, y, z})];
          }
          if (several) {
            for (std::size_t at = row; at <= row + std::size_t(to.x - from.x); ++at) {
              if (!covered[at]) covered[at] = 1, ++covered_count;
            }
          }
        }
      }
    }
  }
  if (several ? covered_count != block.voxel_count() : by_file.empty()) {
    throw input_error(index.path, "its pieces leave " + std::to_string(block.voxel_count() - covered_count) +
                                      " points of WholeExtent " + extent_text(index.whole_extent) + " uncovered");
  }
  if (!several) {
    const VtkImagePiece& piece = index.pieces[std::size_t(std::max(only_piece, 0))];
    glm::ivec3 plo, phi;
    index.piece_box(piece, plo, phi);
    if (glm::any(glm::greaterThan(plo, lo)) || glm::any(glm::lessThan(phi, hi))) {
      throw input_error(index.path, "its piece, Extent " + extent_text(piece.extent) +
                                        ", does not cover the points asked for (WholeExtent " +
                                        extent_text(index.whole_extent) + ")");
    }
  }
  // 8- and 16-bit unsigned arrays are kept as they are stored (the floats read are their exact values).
  const auto keep = [&]<class T>(VoxelType type) {
    Volume typed;
    typed.spacing = block.spacing;
    typed.description = block.description;
    allocate_volume(typed, block.dims, index.path, type);
    T* dst = typed_voxels<T>(typed);
    for (std::size_t i = 0; i < block.voxel_count(); ++i) dst[i] = T(block.values[i]);
    block = std::move(typed);
  };
  if (stored_type == "UInt8") keep.template operator()<std::uint8_t>(VoxelType::UInt8);
  else if (stored_type == "UInt16") keep.template operator()<std::uint16_t>(VoxelType::UInt16);
  block.update_range();
  return block;
}

}  // namespace

bool is_vtk_piece_index(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : to_lower(path.substr(dot));
  return ext == ".pvti" || ext == ".pvtu";
}

VtkImageIndex read_vtk_image_index(const std::string& path, const std::string& array) {
  const VtkXmlFile f(path, {"ImageData", "PImageData"});
  return index_of(f, array);
}

VtkImageIndex read_vtk_image_parts_index(const std::vector<std::string>& files, const std::string& array,
                                         const std::string& name) {
  PVR_CHECK(!files.empty(), "a grid in parts needs a part");
  VtkImageIndex whole;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (file_extension(files[i]) != ".vti")
      throw input_error(files[i], "a part of " + name + ": parts of a grid are read from .vti files");
    const VtkXmlFile f(files[i], {"ImageData"});
    const VtkImageIndex part = index_of(f, i == 0 ? array : whole.array);
    if (i == 0) {
      whole = part;
      whole.path = name;
      whole.pieces.clear();
    } else {
      if (part.spacing != whole.spacing || part.axis != whole.axis || part.flip != whole.flip)
        throw input_error(files[i], "its Spacing or Direction differs from " + files[0] + "'s (parts of " + name + ")");
      for (std::size_t j = 0; j < 6; j += 2) {
        whole.whole_extent[j] = std::min(whole.whole_extent[j], part.whole_extent[j]);
        whole.whole_extent[j + 1] = std::max(whole.whole_extent[j + 1], part.whole_extent[j + 1]);
      }
    }
    for (VtkImagePiece p : part.pieces) {
      p.file = files[i];  // found again in its file by its Extent
      whole.pieces.push_back(std::move(p));
    }
  }
  return whole;
}

Volume read_vtk_image_block(const VtkImageIndex& index, glm::ivec3 lo, glm::ivec3 hi, PieceReads* reads,
                            int only_piece) {
  return read_block(index, lo, hi, reads, only_piece, nullptr);
}

Volume read_vtk_image(const std::string& path, const std::string& array) {
  // A .vti is read and parsed once: its index and its pieces are in the one file.
  const VtkXmlFile f(path, {"ImageData", "PImageData"});
  const VtkImageIndex index = index_of(f, array);
  return read_block(index, glm::ivec3(0), index.dims() - 1, nullptr, -1, f.type() == "ImageData" ? &f : nullptr);
}

}  // namespace pvr
