#pragma once
// The tests' own VTK XML writer: a Volume as .vti (or a .pvti of pieces) and a
// TetMesh as .vtu (or a .pvtu of pieces with a layer of ghost cells), in every
// encoding the readers take — ascii, binary (base64), appended raw or base64;
// UInt32 or UInt64 headers; zlib or none; either byte order — as VTK lays them out.
#include <zlib.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "pvr/core/volume.hpp"
#include "pvr/irregular/mesh/tet_mesh.hpp"

namespace pvr::test {

struct VtkXmlWriteOptions {
  enum class Format { Ascii, Binary, Appended } format = Format::Appended;
  bool zlib = false;
  bool header64 = false;
  bool big_endian = false;
  bool appended_base64 = false;
  std::size_t block_size = 1000;  // small, so arrays take several blocks
  std::string name() const {
    std::string s = format == Format::Ascii    ? "ascii"
                    : format == Format::Binary ? "binary"
                    : appended_base64          ? "appended64"
                                               : "appended";
    return s + (zlib ? "_zlib" : "") + (header64 ? "_h64" : "") + (big_endian ? "_be" : "");
  }
};

inline std::string base64_encode(const std::vector<std::uint8_t>& in) {
  static const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const std::uint32_t b = std::uint32_t(in[i]) << 16 | (i + 1 < in.size() ? std::uint32_t(in[i + 1]) << 8 : 0) |
                            (i + 2 < in.size() ? std::uint32_t(in[i + 2]) : 0);
    out += a[b >> 18 & 63];
    out += a[b >> 12 & 63];
    out += i + 1 < in.size() ? a[b >> 6 & 63] : '=';
    out += i + 2 < in.size() ? a[b & 63] : '=';
  }
  return out;
}

// A typed array in the file's byte order.
struct XmlArray {
  std::string type, name;
  int components = 1;
  std::vector<std::uint8_t> bytes;
  std::string ascii;
};

template <class T>
XmlArray make_array(const std::string& type, const std::string& name, int components, const std::vector<T>& values,
                    bool big_endian) {
  XmlArray a{type, name, components, {}, {}};
  a.bytes.resize(values.size() * sizeof(T));
  std::ostringstream text;
  text.precision(17);
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, &values[i], sizeof(T));
    if (big_endian != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof(T));
    std::memcpy(a.bytes.data() + i * sizeof(T), b, sizeof(T));
    if constexpr (sizeof(T) == 1) text << int(values[i]) << ' ';
    else text << values[i] << ' ';
  }
  a.ascii = text.str();
  return a;
}

class VtkXmlWriter {
 public:
  explicit VtkXmlWriter(VtkXmlWriteOptions o) : o_(o) {}

  // The <DataArray> element; appended data is gathered for the end of the file.
  std::string element(const XmlArray& a) {
    std::string head = "<DataArray type=\"" + a.type + "\" Name=\"" + a.name + "\" NumberOfComponents=\"" +
                       std::to_string(a.components) + "\"";
    using F = VtkXmlWriteOptions::Format;
    if (o_.format == F::Ascii) return head + " format=\"ascii\">" + a.ascii + "</DataArray>\n";
    const auto [header, body] = encode(a.bytes);
    if (o_.format == F::Binary) {
      // VTK encodes a compressed array's header apart from its blocks.
      const std::string text =
          o_.zlib ? base64_encode(header) + base64_encode(body) : base64_encode(concat(header, body));
      return head + " format=\"binary\">" + text + "</DataArray>\n";
    }
    const std::string offset = std::to_string(appended_size());
    if (o_.appended_base64) {
      appended_text_ += o_.zlib ? base64_encode(header) + base64_encode(body) : base64_encode(concat(header, body));
    } else {
      appended_.insert(appended_.end(), header.begin(), header.end());
      appended_.insert(appended_.end(), body.begin(), body.end());
    }
    return head + " format=\"appended\" offset=\"" + offset + "\"/>\n";
  }

  std::string root(const std::string& type) const {
    return "<?xml version=\"1.0\"?>\n<VTKFile type=\"" + type + "\" version=\"1.0\" byte_order=\"" +
           (o_.big_endian ? "BigEndian" : "LittleEndian") + "\" header_type=\"" + (o_.header64 ? "UInt64" : "UInt32") +
           "\"" + (o_.zlib ? " compressor=\"vtkZLibDataCompressor\"" : "") + ">\n";
  }
  std::string appended_block() const {
    if (o_.format != VtkXmlWriteOptions::Format::Appended) return "";
    std::string s = std::string("<AppendedData encoding=\"") + (o_.appended_base64 ? "base64" : "raw") + "\">\n_";
    if (o_.appended_base64) s += appended_text_;
    else s.append(appended_.begin(), appended_.end());
    return s + "\n</AppendedData>\n";
  }
  bool big_endian() const { return o_.big_endian; }

 private:
  static std::vector<std::uint8_t> concat(std::vector<std::uint8_t> a, const std::vector<std::uint8_t>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  }
  void put_word(std::vector<std::uint8_t>& out, std::uint64_t v) const {
    std::uint8_t b[8];
    const int n = o_.header64 ? 8 : 4;
    if (n == 8) std::memcpy(b, &v, 8);
    else {
      const std::uint32_t u = std::uint32_t(v);
      std::memcpy(b, &u, 4);
    }
    if (o_.big_endian != (std::endian::native == std::endian::big)) std::reverse(b, b + n);
    out.insert(out.end(), b, b + n);
  }
  std::pair<std::vector<std::uint8_t>, std::vector<std::uint8_t>> encode(const std::vector<std::uint8_t>& raw) const {
    std::vector<std::uint8_t> header, body;
    if (!o_.zlib) {
      put_word(header, raw.size());
      return {header, raw};
    }
    const std::size_t blocks = (raw.size() + o_.block_size - 1) / o_.block_size;
    std::vector<std::uint64_t> sizes;
    for (std::size_t b = 0; b < blocks; ++b) {
      const std::size_t n = std::min(o_.block_size, raw.size() - b * o_.block_size);
      uLongf out = compressBound(uLong(n));
      std::vector<std::uint8_t> z(out);
      compress2(z.data(), &out, raw.data() + b * o_.block_size, uLong(n), 6);
      body.insert(body.end(), z.begin(), z.begin() + long(out));
      sizes.push_back(out);
    }
    put_word(header, blocks);
    put_word(header, o_.block_size);
    put_word(header, raw.size() % o_.block_size);
    for (auto s : sizes) put_word(header, s);
    return {header, body};
  }
  std::size_t appended_size() const { return o_.appended_base64 ? appended_text_.size() : appended_.size(); }

  VtkXmlWriteOptions o_;
  std::vector<std::uint8_t> appended_;
  std::string appended_text_;
};

inline std::string extent_text(const std::array<int, 6>& e) {
  std::string s;
  for (int v : e) s += (s.empty() ? "" : " ") + std::to_string(v);
  return s;
}

// Writes the points of `extent` (inclusive, within the volume) as one .vti piece.
inline void write_vti(const std::string& path, const Volume& v, const VtkXmlWriteOptions& o,
                      std::array<int, 6> extent = {}, const std::string& direction = "") {
  if (extent == std::array<int, 6>{}) extent = {0, v.dims.x - 1, 0, v.dims.y - 1, 0, v.dims.z - 1};
  std::vector<float> values;
  for (int z = extent[4]; z <= extent[5]; ++z)
    for (int y = extent[2]; y <= extent[3]; ++y)
      for (int x = extent[0]; x <= extent[1]; ++x) values.push_back(v.at(x, y, z));
  VtkXmlWriter w(o);
  std::ostringstream s;
  s.precision(17);
  s << w.root("ImageData") << "<ImageData WholeExtent=\"" << extent_text(extent) << "\" Origin=\"0 0 0\" Spacing=\""
    << v.spacing.x << ' ' << v.spacing.y << ' ' << v.spacing.z << "\""
    << (direction.empty() ? "" : " Direction=\"" + direction + "\"") << ">\n";
  s << "<Piece Extent=\"" << extent_text(extent) << "\">\n<PointData Scalars=\"scalars\">\n";
  s << w.element(make_array("Float32", "scalars", 1, values, o.big_endian));
  s << "</PointData>\n<CellData/>\n</Piece>\n</ImageData>\n" << w.appended_block() << "</VTKFile>\n";
  std::ofstream(path, std::ios::binary) << s.str();
}

// A .pvti of splits.x * splits.y * splits.z pieces (sharing their boundary points), each its own .vti beside it.
inline void write_pvti(const std::string& path, const Volume& v, const VtkXmlWriteOptions& o, glm::ivec3 splits) {
  const std::filesystem::path p(path);
  std::ostringstream s;
  s.precision(17);
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PImageData\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt32\">\n";
  s << "<PImageData WholeExtent=\"0 " << v.dims.x - 1 << " 0 " << v.dims.y - 1 << " 0 " << v.dims.z - 1
    << "\" GhostLevel=\"0\" Origin=\"0 0 0\" Spacing=\"" << v.spacing.x << ' ' << v.spacing.y << ' ' << v.spacing.z
    << "\">\n";
  s << "<PPointData Scalars=\"scalars\"><PDataArray type=\"Float32\" Name=\"scalars\"/></PPointData>\n";
  const auto cut = [](int n, int parts, int i) { return i * (n - 1) / parts; };
  int k = 0;
  for (int z = 0; z < splits.z; ++z)
    for (int y = 0; y < splits.y; ++y)
      for (int x = 0; x < splits.x; ++x, ++k) {
        const std::array<int, 6> e{cut(v.dims.x, splits.x, x), cut(v.dims.x, splits.x, x + 1),
                                   cut(v.dims.y, splits.y, y), cut(v.dims.y, splits.y, y + 1),
                                   cut(v.dims.z, splits.z, z), cut(v.dims.z, splits.z, z + 1)};
        const std::string name = p.stem().string() + "_" + std::to_string(k) + ".vti";
        write_vti((p.parent_path() / name).string(), v, o, e);
        s << "<Piece Extent=\"" << extent_text(e) << "\" Source=\"" << name << "\"/>\n";
      }
  s << "</PImageData>\n</VTKFile>\n";
  std::ofstream(path, std::ios::binary) << s.str();
}

// Writes tetrahedra `tets` of the mesh (indices into mesh.tets; empty: all) as one .vtu,
// with only the points they use; `ghost` marks those that are vtkGhostType duplicates.
inline void write_vtu(const std::string& path, const TetMesh& m, const VtkXmlWriteOptions& o,
                      std::vector<std::size_t> tets = {}, const std::vector<std::uint8_t>& ghost = {}) {
  if (tets.empty()) {
    for (std::size_t t = 0; t < m.tets.size(); ++t) tets.push_back(t);
  }
  std::map<std::uint32_t, std::int64_t> local;
  std::vector<double> xyz;
  std::vector<float> scalars;
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types;
  for (std::size_t t : tets) {
    for (std::uint32_t v : m.tets[t]) {
      auto [it, added] = local.try_emplace(v, std::int64_t(local.size()));
      if (added) {
        xyz.insert(xyz.end(), {m.positions[v].x, m.positions[v].y, m.positions[v].z});
        scalars.push_back(float(m.scalars[v]));
      }
      connectivity.push_back(it->second);
    }
    offsets.push_back(std::int64_t(connectivity.size()));
    types.push_back(10);
  }
  VtkXmlWriter w(o);
  std::ostringstream s;
  s << w.root("UnstructuredGrid") << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << local.size()
    << "\" NumberOfCells=\"" << tets.size() << "\">\n";
  s << "<PointData Scalars=\"scalars\">\n"
    << w.element(make_array("Float32", "scalars", 1, scalars, o.big_endian)) << "</PointData>\n";
  s << "<CellData>\n";
  if (!ghost.empty()) s << w.element(make_array("UInt8", "vtkGhostType", 1, ghost, o.big_endian));
  s << "</CellData>\n<Points>\n"
    << w.element(make_array("Float64", "Points", 3, xyz, o.big_endian)) << "</Points>\n<Cells>\n";
  s << w.element(make_array("Int64", "connectivity", 1, connectivity, o.big_endian));
  s << w.element(make_array("Int64", "offsets", 1, offsets, o.big_endian));
  s << w.element(make_array("UInt8", "types", 1, types, o.big_endian));
  s << "</Cells>\n</Piece>\n</UnstructuredGrid>\n" << w.appended_block() << "</VTKFile>\n";
  std::ofstream(path, std::ios::binary) << s.str();
}

// A .pvtu of `pieces` slabs along x (by tetrahedron centroid), each with the
// tetrahedra of the neighbouring slabs that share a vertex with it as ghost cells.
inline void write_pvtu(const std::string& path, const TetMesh& m, const VtkXmlWriteOptions& o, int pieces) {
  const std::filesystem::path p(path);
  std::vector<int> owner(m.tets.size());
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    double x = 0;
    for (auto v : m.tets[t]) x += m.positions[v].x / 4;
    owner[t] = std::clamp(int((x - m.lo.x) / (m.hi.x - m.lo.x) * pieces), 0, pieces - 1);
  }
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt32\">\n";
  s << "<PUnstructuredGrid GhostLevel=\"1\">\n<PPointData Scalars=\"scalars\"><PDataArray type=\"Float32\" "
       "Name=\"scalars\"/></PPointData>\n";
  s << "<PCellData><PDataArray type=\"UInt8\" Name=\"vtkGhostType\"/></PCellData>\n";
  s << "<PPoints><PDataArray type=\"Float64\" NumberOfComponents=\"3\"/></PPoints>\n";
  for (int k = 0; k < pieces; ++k) {
    std::vector<std::uint8_t> touches(m.positions.size());
    for (std::size_t t = 0; t < m.tets.size(); ++t)
      if (owner[t] == k)
        for (auto v : m.tets[t]) touches[v] = 1;
    std::vector<std::size_t> tets;
    std::vector<std::uint8_t> ghost;
    for (std::size_t t = 0; t < m.tets.size(); ++t) {
      const bool near =
          std::any_of(m.tets[t].begin(), m.tets[t].end(), [&](std::uint32_t v) { return touches[v] != 0; });
      if (owner[t] == k || near) tets.push_back(t), ghost.push_back(owner[t] == k ? 0 : 1);
    }
    const std::string name = p.stem().string() + "_" + std::to_string(k) + ".vtu";
    write_vtu((p.parent_path() / name).string(), m, o, tets, ghost);
    s << "<Piece Source=\"" << name << "\"/>\n";
  }
  s << "</PUnstructuredGrid>\n</VTKFile>\n";
  std::ofstream(path, std::ios::binary) << s.str();
}

}  // namespace pvr::test
