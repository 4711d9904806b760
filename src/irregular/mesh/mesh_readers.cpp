#include "pvr/irregular/mesh/mesh_readers.hpp"

#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>

#include "pvr/core/error.hpp"
#include "pvr/core/file_names.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/irregular/mesh/cell_splitting.hpp"
#include "pvr/irregular/mesh/vtk_xml_mesh.hpp"
#include "pvr/io/binary_data.hpp"

namespace pvr {
namespace {

// Whitespace-separated tokens of a text file with '#' comments, each with its line.
class Tokens {
 public:
  Tokens(const std::vector<std::uint8_t>& bytes, std::string file, std::size_t start = 0, std::size_t line = 1)
      : bytes_(bytes), file_(std::move(file)), at_(start), line_(line) {}

  bool next(std::string& token) {
    token.clear();
    while (at_ < bytes_.size()) {
      const char c = char(bytes_[at_]);
      if (c == '#') {
        while (at_ < bytes_.size() && bytes_[at_] != '\n') ++at_;
      } else if (c == '\n') {
        ++line_, ++at_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++at_;
      } else {
        break;
      }
    }
    while (at_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[at_]))) token += char(bytes_[at_++]);
    return !token.empty();
  }
  std::string expect(const std::string& what) {
    std::string t;
    if (!next(t)) throw error("the file ends; expected " + what);
    return t;
  }
  long long integer(const std::string& what, long long lo, long long hi) {
    const std::string t = expect(what);
    const auto v = parse_integer(t);
    if (!v || *v < lo || *v > hi) throw error("expected " + what + ", found '" + t + "'");
    return *v;
  }
  double real(const std::string& what) {
    const std::string t = expect(what);
    const auto v = parse_finite_real(t);
    if (!v) throw error("expected " + what + " (a finite number), found '" + t + "'");
    return *v;
  }
  // The rest of the current line is skipped (VTK's keywords end their lines).
  void skip_line() {
    while (at_ < bytes_.size() && bytes_[at_] != '\n') ++at_;
    if (at_ < bytes_.size()) ++at_, ++line_;
  }
  InputError error(const std::string& what) const { return input_error_at_line(file_, line_, what); }
  std::size_t offset() const { return at_; }
  std::uint64_t remaining() const { return bytes_.size() - std::min<std::size_t>(at_, bytes_.size()); }
  void seek(std::size_t at) { at_ = at; }
  std::size_t line() const { return line_; }
  const std::string& file() const { return file_; }

 private:
  const std::vector<std::uint8_t>& bytes_;
  std::string file_;
  std::size_t at_ = 0, line_ = 1;
};

constexpr long long kMaxCount = 1ll << 31;

}  // namespace

TetMesh read_tet_file(const std::string& path) {
  const auto bytes = read_file_bytes(path);
  Tokens in(bytes, path);
  if (in.expect("the magic word TET") != "TET") throw in.error("expected the magic word TET on the first line");
  TetMesh m;
  m.description = path;
  const long long nv = in.integer("the vertex count", 0, kMaxCount), nt = in.integer("the tetrahedron count", 0, kMaxCount);
  // "x y z s" and "i j k l": at least 8 characters each.
  check_room(std::uint64_t(nv) + std::uint64_t(nt), 8.0, in.remaining(), path, "the vertices and tetrahedra");
  m.positions.resize(std::size_t(nv));
  m.scalars.resize(std::size_t(nv));
  for (long long i = 0; i < nv; ++i) {
    const std::string what = "vertex " + std::to_string(i);
    m.positions[std::size_t(i)] = {in.real(what + " x"), in.real(what + " y"), in.real(what + " z")};
    m.scalars[std::size_t(i)] = in.real(what + " scalar");
  }
  m.tets.resize(std::size_t(nt));
  for (long long t = 0; t < nt; ++t)
    for (int k = 0; k < 4; ++k) {
      m.tets[std::size_t(t)][std::size_t(k)] =
          std::uint32_t(in.integer("index " + std::to_string(k) + " of tetrahedron " + std::to_string(t), 0, nv - 1));
    }
  std::string extra;
  if (in.next(extra)) throw in.error("unexpected '" + extra + "' after the last tetrahedron");
  finish_tet_mesh(m, path);
  return m;
}

TetMesh read_tetgen(const std::string& path) {
  const std::string stem = file_stem(path), node_path = stem + ".node", ele_path = stem + ".ele";
  TetMesh m;
  m.description = stem + ".{node,ele}";
  long long first_index = 0;
  {
    const auto bytes = read_file_bytes(node_path);
    Tokens in(bytes, node_path);
    const long long n = in.integer("the point count", 0, kMaxCount);
    if (in.integer("the dimension", 3, 3) != 3) throw in.error("expected dimension 3");
    const long long attributes = in.integer("the attribute count", 0, 1 << 20);
    const long long markers = in.integer("the boundary-marker flag (0 or 1)", 0, 1);
    if (attributes < 1) throw in.error("the points have no attribute: the first attribute is the scalar to render");
    check_room(std::uint64_t(n), 2.0 * double(4 + attributes + markers), in.remaining(), node_path, "the points");
    m.positions.resize(std::size_t(n));
    m.scalars.resize(std::size_t(n));
    for (long long i = 0; i < n; ++i) {
      const long long index = in.integer("the index of point " + std::to_string(i), 0, kMaxCount);
      if (i == 0) first_index = index;
      if (index != first_index + i) throw in.error("points must be numbered in order; expected " + std::to_string(first_index + i));
      m.positions[std::size_t(i)] = {in.real("x"), in.real("y"), in.real("z")};
      m.scalars[std::size_t(i)] = in.real("the first attribute");
      for (long long a = 1; a < attributes; ++a) in.real("attribute " + std::to_string(a));
      if (markers) in.integer("the boundary marker", -kMaxCount, kMaxCount);
    }
  }
  {
    const auto bytes = read_file_bytes(ele_path);
    Tokens in(bytes, ele_path);
    const long long n = in.integer("the tetrahedron count", 0, kMaxCount);
    const long long per = in.integer("the nodes per tetrahedron (4 or 10)", 4, 10);
    if (per != 4 && per != 10) throw in.error("expected 4 or 10 nodes per tetrahedron");
    const long long attributes = in.integer("the region-attribute count", 0, 1 << 20);
    const long long count = (long long)m.positions.size();
    check_room(std::uint64_t(n), 2.0 * double(1 + per + attributes), in.remaining(), ele_path, "the tetrahedra");
    m.tets.resize(std::size_t(n));
    for (long long t = 0; t < n; ++t) {
      in.integer("the index of tetrahedron " + std::to_string(t), 0, kMaxCount);
      for (long long k = 0; k < per; ++k) {
        const long long v = in.integer("a node of tetrahedron " + std::to_string(t), first_index, first_index + count - 1);
        if (k < 4) m.tets[std::size_t(t)][std::size_t(k)] = std::uint32_t(v - first_index);  // corner nodes only
      }
      for (long long a = 0; a < attributes; ++a) in.real("a region attribute");
    }
  }
  finish_tet_mesh(m, m.description);
  return m;
}

TetMesh read_vtk_unstructured(const std::string& path) {
  const auto bytes = read_file_bytes(path);
  // Header: version line, title line, ASCII|BINARY, DATASET UNSTRUCTURED_GRID.
  const auto line_text = [&](std::size_t& at) {
    std::string s;
    while (at < bytes.size() && bytes[at] != '\n') s += char(bytes[at++]);
    if (at < bytes.size()) ++at;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    return s;
  };
  std::size_t at = 0;
  const std::string version = line_text(at);
  if (version.rfind("# vtk DataFile Version", 0) != 0) throw input_error_at_line(path, 1, "not a legacy VTK file (expected '# vtk DataFile Version')");
  line_text(at);  // title
  const std::string mode = line_text(at);
  const bool binary = mode.rfind("BINARY", 0) == 0;
  if (!binary && mode.rfind("ASCII", 0) != 0) throw input_error_at_line(path, 3, "expected ASCII or BINARY, found '" + mode + "'");
  Tokens tokens(bytes, path, at, 4);
  std::string word = tokens.expect("DATASET");
  if (word != "DATASET" || tokens.expect("UNSTRUCTURED_GRID") != "UNSTRUCTURED_GRID") {
    throw tokens.error("expected DATASET UNSTRUCTURED_GRID");
  }
  TetMesh m;
  m.description = path;
  // Binary arrays start on the line after their keyword line, big-endian.
  const auto binary_start = [&]() {
    tokens.skip_line();
    return tokens.offset();
  };
  const auto read_reals = [&](std::size_t n, const std::string& type, const std::string& what, auto store) {
    if (!binary) {
      for (std::size_t i = 0; i < n; ++i) store(i, tokens.real(what));
      return;
    }
    const std::size_t size = type == "double" ? 8 : type == "float" ? 4 : 0;
    if (!size) throw tokens.error(what + ": expected float or double, found '" + type + "'");
    std::size_t start = binary_start();
    if (start + n * size > bytes.size()) {
      throw input_error_at_offset(path, start, what + ": truncated, expected " + std::to_string(n * size) + " bytes, found " +
                                                   std::to_string(bytes.size() - start));
    }
    for (std::size_t i = 0; i < n; ++i, start += size) {
      double v;
      if (size == 8) {
        std::uint64_t u;
        std::memcpy(&u, &bytes[start], 8);
        if constexpr (std::endian::native == std::endian::little) u = __builtin_bswap64(u);
        std::memcpy(&v, &u, 8);
      } else {
        std::uint32_t u;
        std::memcpy(&u, &bytes[start], 4);
        if constexpr (std::endian::native == std::endian::little) u = __builtin_bswap32(u);
        float f;
        std::memcpy(&f, &u, 4);
        v = f;
      }
      if (!std::isfinite(v)) throw input_error_at_offset(path, start, what + ": not a finite number");
      store(i, v);
    }
    tokens.seek(start);
  };
  // Binary integers are big-endian int32, or int64 for VTK 5.1's vtktypeint64 arrays.
  const auto read_ints = [&](std::size_t n, const std::string& what, auto store, std::size_t width = 4) {
    if (!binary) {
      for (std::size_t i = 0; i < n; ++i) store(i, tokens.integer(what, -kMaxCount, kMaxCount));
      return;
    }
    std::size_t start = binary_start();
    if (start + n * width > bytes.size()) {
      throw input_error_at_offset(path, start, what + ": truncated, expected " + std::to_string(n * width) + " bytes");
    }
    for (std::size_t i = 0; i < n; ++i, start += width) {
      long long v;
      if (width == 8) {
        std::uint64_t u;
        std::memcpy(&u, &bytes[start], 8);
        if constexpr (std::endian::native == std::endian::little) u = __builtin_bswap64(u);
        v = (long long)u;
        if (v < -kMaxCount || v > kMaxCount) throw input_error_at_offset(path, start, what + ": value out of range");
      } else {
        std::uint32_t u;
        std::memcpy(&u, &bytes[start], 4);
        if constexpr (std::endian::native == std::endian::little) u = __builtin_bswap32(u);
        v = std::int32_t(u);
      }
      store(i, v);
    }
    tokens.seek(start);
  };
  const auto int_width = [&](const std::string& type) -> std::size_t {
    if (type == "vtktypeint64") return 8;
    if (type == "vtktypeint32") return 4;
    throw tokens.error("expected vtktypeint64 or vtktypeint32, found '" + type + "'");
  };
  std::vector<long long> cells;
  std::vector<long long> types;
  std::size_t cell_count = 0;
  bool have_scalars = false, in_cells = false;
  while (tokens.next(word)) {
    if (word == "POINTS") {
      const auto n = std::size_t(tokens.integer("the point count", 0, kMaxCount));
      const std::string type = tokens.expect("the point type");
      check_room(n, binary ? (type == "double" ? 24.0 : 12.0) : 6.0, tokens.remaining(), path, "POINTS");
      m.positions.resize(n);
      read_reals(n * 3, type, "POINTS", [&](std::size_t i, double v) { m.positions[i / 3][int(i % 3)] = v; });
    } else if (word == "CELLS") {
      cell_count = std::size_t(tokens.integer("the cell count", 0, kMaxCount));
      const auto size = std::size_t(tokens.integer("the CELLS list size", 0, kMaxCount));
      std::string peek;
      const std::size_t here = tokens.offset();
      if (tokens.next(peek) && peek == "OFFSETS") {
        // VTK 5.1: CELLS <offsets> <connectivity size>, then the two arrays; as the legacy list.
        if (cell_count < 1) throw tokens.error("CELLS: a 5.1 offsets array has at least one entry");
        check_room(std::uint64_t(cell_count) + size, binary ? 4.0 : 2.0, tokens.remaining(), path, "OFFSETS and CONNECTIVITY");
        std::vector<long long> offsets(cell_count), connectivity(size);
        read_ints(cell_count, "OFFSETS", [&](std::size_t i, long long v) { offsets[i] = v; }, int_width(tokens.expect("the offsets type")));
        if (tokens.expect("CONNECTIVITY") != "CONNECTIVITY") throw tokens.error("expected CONNECTIVITY after OFFSETS");
        read_ints(size, "CONNECTIVITY", [&](std::size_t i, long long v) { connectivity[i] = v; },
                  int_width(tokens.expect("the connectivity type")));
        cell_count -= 1;
        for (std::size_t c = 0; c < cell_count; ++c) {
          const long long a = offsets[c], b = offsets[c + 1];
          if (a < 0 || b < a || std::size_t(b) > size) {
            throw tokens.error("OFFSETS: cell " + std::to_string(c) + " spans " + std::to_string(a) + ".." + std::to_string(b) +
                               " of a connectivity array of " + std::to_string(size));
          }
          cells.push_back(b - a);
          cells.insert(cells.end(), connectivity.begin() + a, connectivity.begin() + b);
        }
      } else {
        tokens.seek(here);
        check_room(size, binary ? 4.0 : 2.0, tokens.remaining(), path, "CELLS");
        cells.resize(size);
        read_ints(size, "CELLS", [&](std::size_t i, long long v) { cells[i] = v; });
      }
    } else if (word == "CELL_TYPES") {
      const auto n = std::size_t(tokens.integer("the cell-type count", 0, kMaxCount));
      if (n != cell_count) throw tokens.error("CELL_TYPES " + std::to_string(n) + " but CELLS " + std::to_string(cell_count));
      check_room(n, binary ? 4.0 : 2.0, tokens.remaining(), path, "CELL_TYPES");
      types.resize(n);
      read_ints(n, "CELL_TYPES", [&](std::size_t i, long long v) { types[i] = v; });
    } else if (word == "POINT_DATA") {
      in_cells = false;
      const auto n = std::size_t(tokens.integer("the point-data count", 0, kMaxCount));
      if (n != m.positions.size()) throw tokens.error("POINT_DATA " + std::to_string(n) + " for " + std::to_string(m.positions.size()) + " points");
    } else if (word == "CELL_DATA") {
      tokens.integer("the cell-data count", 0, kMaxCount);
      in_cells = true;
    } else if (word == "SCALARS") {
      tokens.expect("the array name");
      const std::string type = tokens.expect("the scalar type");
      std::string next = tokens.expect("LOOKUP_TABLE or a component count");
      if (next != "LOOKUP_TABLE") {
        if (next != "1") throw tokens.error("only one-component scalars are read, found " + next + " components");
        next = tokens.expect("LOOKUP_TABLE");
      }
      if (next != "LOOKUP_TABLE") throw tokens.error("expected LOOKUP_TABLE");
      tokens.expect("the lookup table's name");
      const bool wanted = !in_cells && !have_scalars;
      const std::size_t n = in_cells ? cell_count : m.positions.size();
      check_room(n, binary ? 4.0 : 2.0, tokens.remaining(), path, "SCALARS");
      if (wanted) m.scalars.resize(n);
      const auto store = [&](std::size_t i, double v) {
        if (wanted) m.scalars[i] = v;
      };
      if (type == "float" || type == "double") {
        read_reals(n, type, "SCALARS", store);
      } else if (type == "int" || (!binary && (type == "short" || type == "long" || type == "char" ||
                                               type == "unsigned_char" || type == "unsigned_short" || type == "unsigned_int"))) {
        read_ints(n, "SCALARS", [&](std::size_t i, long long v) { store(i, double(v)); });
      } else {
        throw tokens.error("scalars of type '" + type + "' are not read (float, double or int)");
      }
      have_scalars = have_scalars || wanted;
    } else if (word == "FIELD" || word == "VECTORS" || word == "NORMALS" || word == "TENSORS" || word == "TEXTURE_COORDINATES") {
      break;  // nothing more this reader needs
    } else {
      throw tokens.error("unexpected '" + word + "'");
    }
  }
  if (!have_scalars) throw input_error(path, "no POINT_DATA SCALARS: the scalar to render is missing");
  if (types.size() != cell_count) throw input_error(path, "CELLS without CELL_TYPES");
  std::size_t k = 0;
  for (std::size_t c = 0; c < cell_count; ++c) {
    if (k >= cells.size()) throw input_error(path, "the CELLS list ends inside cell " + std::to_string(c));
    const long long n = cells[k++];
    if (n < 1 || k + std::size_t(n) > cells.size()) throw input_error(path, "cell " + std::to_string(c) + " has a bad point count");
    if (!is_splittable_vtk_cell(int(types[c]))) {
      throw input_error(path, "cell " + std::to_string(c) + " is of VTK type " + std::to_string(types[c]) +
                                  "; read are tetrahedra (10), voxels (11), hexahedra (12), wedges (13) and pyramids (14)");
    }
    if (n != vtk_cell_points(int(types[c]))) {
      throw input_error(path, "cell " + std::to_string(c) + " of VTK type " + std::to_string(types[c]) + " lists " + std::to_string(n) +
                                  " points, expected " + std::to_string(vtk_cell_points(int(types[c]))));
    }
    std::uint32_t ids[8];
    for (long long j = 0; j < n; ++j) {
      const long long v = cells[k++];
      if (v < 0 || v >= (long long)m.positions.size()) {
        throw input_error(path, "cell " + std::to_string(c) + " uses point " + std::to_string(v) + " of " + std::to_string(m.positions.size()));
      }
      ids[j] = std::uint32_t(v);
    }
    m.dropped_tets += split_vtk_cell(int(types[c]), std::span<const std::uint32_t>(ids, std::size_t(n)), m.positions, m.tets);
  }
  finish_tet_mesh(m, path);
  return m;
}

TetMesh read_tet_mesh(const std::string& path, const std::string& array) {
  const std::string ext = file_extension(path);
  if (ext == ".vtu" || ext == ".pvtu") return read_vtk_mesh(path, array);
  if (!array.empty()) throw input_error(path, "--array names a point-data array of a VTK XML file (.vtu, .pvtu); this is a " + ext + " file");
  if (ext == ".tet") return read_tet_file(path);
  if (ext == ".node" || ext == ".ele") return read_tetgen(path);
  if (ext == ".vtk") return read_vtk_unstructured(path);
  throw input_error(path, "unknown mesh format '" + ext + "', expected .tet, .node/.ele (TetGen), .vtk, .vtu or .pvtu");
}

}  // namespace pvr
