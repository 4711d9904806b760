// Legacy VTK UNSTRUCTURED_GRID (4.2's CELLS lists and 5.1's OFFSETS and
// CONNECTIVITY), ASCII or BINARY (big-endian): the points, the cells split into
// tetrahedra, and the first POINT_DATA SCALARS array as the scalar.
#include <bit>
#include <cmath>
#include <cstring>

#include "pvr/core/error.hpp"
#include "pvr/io/binary_data.hpp"
#include "pvr/io/text_tokens.hpp"
#include "pvr/irregular/mesh/cell_splitting.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"

namespace pvr {
namespace {

// The arrays of the file's sections, ASCII tokens or big-endian binary after
// their keyword's line.
class LegacyArrays {
 public:
  LegacyArrays(const std::vector<std::uint8_t>& bytes, TextTokens& tokens, bool binary)
      : bytes_(bytes), tokens_(tokens), binary_(binary) {}

  bool binary() const { return binary_; }

  // n reals of `type` (float or double), each handed to store(i, v).
  template <class Store>
  void reals(std::size_t n, const std::string& type, const std::string& what, Store store) {
    if (!binary_) {
      for (std::size_t i = 0; i < n; ++i) store(i, tokens_.real(what));
      return;
    }
    const std::size_t size = type == "double" ? 8 : type == "float" ? 4 : 0;
    if (!size) throw tokens_.error(what + ": expected float or double, found '" + type + "'");
    std::size_t at = start(n * size, what, true);
    for (std::size_t i = 0; i < n; ++i, at += size) {
      const double v = size == 8 ? big_endian<double, std::uint64_t>(at) : double(big_endian<float, std::uint32_t>(at));
      if (!std::isfinite(v)) throw input_error_at_offset(tokens_.file(), at, what + ": not a finite number");
      store(i, v);
    }
    tokens_.seek(at);
  }

  // n integers: ASCII, or binary int32 (or int64 for 5.1's vtktypeint64 arrays).
  template <class Store>
  void integers(std::size_t n, const std::string& what, Store store, std::size_t width = 4) {
    if (!binary_) {
      for (std::size_t i = 0; i < n; ++i) store(i, tokens_.integer(what, -kMaxMeshElements, kMaxMeshElements));
      return;
    }
    std::size_t at = start(n * width, what, false);
    for (std::size_t i = 0; i < n; ++i, at += width) {
      long long v;
      if (width == 8) {
        v = (long long)big_endian<std::uint64_t, std::uint64_t>(at);
        if (v < -kMaxMeshElements || v > kMaxMeshElements)
          throw input_error_at_offset(tokens_.file(), at, what + ": value out of range");
      } else {
        v = std::int32_t(big_endian<std::uint32_t, std::uint32_t>(at));
      }
      store(i, v);
    }
    tokens_.seek(at);
  }

  // 5.1's offsets and connectivity arrays name their integer type.
  std::size_t integer_width(const std::string& type) const {
    if (type == "vtktypeint64") return 8;
    if (type == "vtktypeint32") return 4;
    throw tokens_.error("expected vtktypeint64 or vtktypeint32, found '" + type + "'");
  }

 private:
  // Binary arrays start on the line after their keyword line.
  std::size_t start(std::size_t bytes, const std::string& what, bool found) {
    tokens_.skip_line();
    const std::size_t at = tokens_.offset();
    if (at + bytes > bytes_.size()) {
      throw input_error_at_offset(tokens_.file(), at,
                                  what + ": truncated, expected " + std::to_string(bytes) + " bytes" +
                                      (found ? ", found " + std::to_string(bytes_.size() - at) : std::string()));
    }
    return at;
  }
  template <class T, class U>
  T big_endian(std::size_t at) const {
    U u;
    std::memcpy(&u, &bytes_[at], sizeof u);
    if constexpr (std::endian::native == std::endian::little) {
      if constexpr (sizeof(U) == 8) u = __builtin_bswap64(u);
      else u = __builtin_bswap32(u);
    }
    T v;
    std::memcpy(&v, &u, sizeof v);
    return v;
  }

  const std::vector<std::uint8_t>& bytes_;
  TextTokens& tokens_;
  bool binary_;
};

// Each cell as its point count then its points, as 4.2's CELLS list has them.
struct LegacyCells {
  std::vector<long long> list;
  std::size_t count = 0;
  std::vector<long long> types;
};

// The header: version line, title line, ASCII|BINARY, DATASET UNSTRUCTURED_GRID.
// Returns whether the arrays are binary; `tokens` is left after DATASET.
bool read_header(const std::vector<std::uint8_t>& bytes, const std::string& path, std::size_t& after_header) {
  const auto line_text = [&](std::size_t& at) {
    std::string s;
    while (at < bytes.size() && bytes[at] != '\n') s += char(bytes[at++]);
    if (at < bytes.size()) ++at;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    return s;
  };
  std::size_t at = 0;
  const std::string version = line_text(at);
  if (version.rfind("# vtk DataFile Version", 0) != 0)
    throw input_error_at_line(path, 1, "not a legacy VTK file (expected '# vtk DataFile Version')");
  line_text(at);  // title
  const std::string mode = line_text(at);
  const bool binary = mode.rfind("BINARY", 0) == 0;
  if (!binary && mode.rfind("ASCII", 0) != 0)
    throw input_error_at_line(path, 3, "expected ASCII or BINARY, found '" + mode + "'");
  after_header = at;
  return binary;
}

// CELLS n size: 4.2's list, or 5.1's OFFSETS and CONNECTIVITY made into one.
void read_cells(TextTokens& tokens, LegacyArrays& arrays, const std::string& path, LegacyCells& cells) {
  cells.count = std::size_t(tokens.integer("the cell count", 0, kMaxMeshElements));
  const auto size = std::size_t(tokens.integer("the CELLS list size", 0, kMaxMeshElements));
  std::string peek;
  const std::size_t here = tokens.offset();
  if (!(tokens.next(peek) && peek == "OFFSETS")) {
    tokens.seek(here);
    check_room(size, arrays.binary() ? 4.0 : 2.0, tokens.remaining(), path, "CELLS");
    cells.list.resize(size);
    arrays.integers(size, "CELLS", [&](std::size_t i, long long v) { cells.list[i] = v; });
    return;
  }
  // VTK 5.1: CELLS <offsets> <connectivity size>, then the two arrays.
  if (cells.count < 1) throw tokens.error("CELLS: a 5.1 offsets array has at least one entry");
  check_room(std::uint64_t(cells.count) + size, arrays.binary() ? 4.0 : 2.0, tokens.remaining(), path,
             "OFFSETS and CONNECTIVITY");
  std::vector<long long> offsets(cells.count), connectivity(size);
  arrays.integers(
      cells.count, "OFFSETS", [&](std::size_t i, long long v) { offsets[i] = v; },
      arrays.integer_width(tokens.expect("the offsets type")));
  if (tokens.expect("CONNECTIVITY") != "CONNECTIVITY") throw tokens.error("expected CONNECTIVITY after OFFSETS");
  arrays.integers(
      size, "CONNECTIVITY", [&](std::size_t i, long long v) { connectivity[i] = v; },
      arrays.integer_width(tokens.expect("the connectivity type")));
  cells.count -= 1;
  for (std::size_t c = 0; c < cells.count; ++c) {
    const long long a = offsets[c], b = offsets[c + 1];
    if (a < 0 || b < a || std::size_t(b) > size) {
      throw tokens.error("OFFSETS: cell " + std::to_string(c) + " spans " + std::to_string(a) + ".." +
                         std::to_string(b) + " of a connectivity array of " + std::to_string(size));
    }
    cells.list.push_back(b - a);
    cells.list.insert(cells.list.end(), connectivity.begin() + a, connectivity.begin() + b);
  }
}

// SCALARS name type [1] LOOKUP_TABLE table, then n values: kept when `wanted`.
void read_scalars(TextTokens& tokens, LegacyArrays& arrays, const std::string& path, std::size_t n, bool wanted,
                  std::vector<double>& scalars) {
  tokens.expect("the array name");
  const std::string type = tokens.expect("the scalar type");
  std::string next = tokens.expect("LOOKUP_TABLE or a component count");
  if (next != "LOOKUP_TABLE") {
    if (next != "1") throw tokens.error("only one-component scalars are read, found " + next + " components");
    next = tokens.expect("LOOKUP_TABLE");
  }
  if (next != "LOOKUP_TABLE") throw tokens.error("expected LOOKUP_TABLE");
  tokens.expect("the lookup table's name");
  check_room(n, arrays.binary() ? 4.0 : 2.0, tokens.remaining(), path, "SCALARS");
  if (wanted) scalars.resize(n);
  const auto store = [&](std::size_t i, double v) {
    if (wanted) scalars[i] = v;
  };
  if (type == "float" || type == "double") {
    arrays.reals(n, type, "SCALARS", store);
  } else if (type == "int" ||
             (!arrays.binary() && (type == "short" || type == "long" || type == "char" || type == "unsigned_char" ||
                                   type == "unsigned_short" || type == "unsigned_int"))) {
    arrays.integers(n, "SCALARS", [&](std::size_t i, long long v) { store(i, double(v)); });
  } else {
    throw tokens.error("scalars of type '" + type + "' are not read (float, double or int)");
  }
}

// The cells, checked, split into the mesh's tetrahedra.
void add_cells(const LegacyCells& cells, const std::string& path, TetMesh& m) {
  if (cells.types.size() != cells.count) throw input_error(path, "CELLS without CELL_TYPES");
  std::size_t k = 0;
  for (std::size_t c = 0; c < cells.count; ++c) {
    if (k >= cells.list.size()) throw input_error(path, "the CELLS list ends inside cell " + std::to_string(c));
    const long long n = cells.list[k++];
    const int type = int(cells.types[c]);
    if (n < 1 || k + std::size_t(n) > cells.list.size())
      throw input_error(path, "cell " + std::to_string(c) + " has a bad point count");
    if (!is_splittable_vtk_cell(type)) {
      throw input_error(path,
                        "cell " + std::to_string(c) + " is of VTK type " + std::to_string(type) +
                            "; read are tetrahedra (10), voxels (11), hexahedra (12), wedges (13) and pyramids (14)");
    }
    if (n != vtk_cell_points(type)) {
      throw input_error(path, "cell " + std::to_string(c) + " of VTK type " + std::to_string(type) + " lists " +
                                  std::to_string(n) + " points, expected " + std::to_string(vtk_cell_points(type)));
    }
    std::uint32_t ids[8];
    for (long long j = 0; j < n; ++j) {
      const long long v = cells.list[k++];
      if (v < 0 || v >= (long long)m.positions.size()) {
        throw input_error(path, "cell " + std::to_string(c) + " uses point " + std::to_string(v) + " of " +
                                    std::to_string(m.positions.size()));
      }
      ids[j] = std::uint32_t(v);
    }
    m.dropped_tets += split_vtk_cell(type, std::span<const std::uint32_t>(ids, std::size_t(n)), m.positions, m.tets);
  }
}

}  // namespace

TetMesh read_vtk_unstructured(const std::string& path) {
  const auto bytes = read_file_bytes(path);
  std::size_t after_header = 0;
  const bool binary = read_header(bytes, path, after_header);
  TextTokens tokens(bytes, path, TextTokens::Places::Lines, true, after_header, 4);
  std::string word = tokens.expect("DATASET");
  if (word != "DATASET" || tokens.expect("UNSTRUCTURED_GRID") != "UNSTRUCTURED_GRID") {
    throw tokens.error("expected DATASET UNSTRUCTURED_GRID");
  }
  LegacyArrays arrays(bytes, tokens, binary);
  TetMesh m;
  m.description = path;
  LegacyCells cells;
  bool have_scalars = false, in_cells = false;
  while (tokens.next(word)) {
    if (word == "POINTS") {
      const auto n = std::size_t(tokens.integer("the point count", 0, kMaxMeshElements));
      const std::string type = tokens.expect("the point type");
      check_room(n, binary ? (type == "double" ? 24.0 : 12.0) : 6.0, tokens.remaining(), path, "POINTS");
      m.positions.resize(n);
      arrays.reals(n * 3, type, "POINTS", [&](std::size_t i, double v) { m.positions[i / 3][int(i % 3)] = v; });
    } else if (word == "CELLS") {
      read_cells(tokens, arrays, path, cells);
    } else if (word == "CELL_TYPES") {
      const auto n = std::size_t(tokens.integer("the cell-type count", 0, kMaxMeshElements));
      if (n != cells.count)
        throw tokens.error("CELL_TYPES " + std::to_string(n) + " but CELLS " + std::to_string(cells.count));
      check_room(n, binary ? 4.0 : 2.0, tokens.remaining(), path, "CELL_TYPES");
      cells.types.resize(n);
      arrays.integers(n, "CELL_TYPES", [&](std::size_t i, long long v) { cells.types[i] = v; });
    } else if (word == "POINT_DATA") {
      in_cells = false;
      const auto n = std::size_t(tokens.integer("the point-data count", 0, kMaxMeshElements));
      if (n != m.positions.size())
        throw tokens.error("POINT_DATA " + std::to_string(n) + " for " + std::to_string(m.positions.size()) +
                           " points");
    } else if (word == "CELL_DATA") {
      tokens.integer("the cell-data count", 0, kMaxMeshElements);
      in_cells = true;
    } else if (word == "SCALARS") {
      const bool wanted = !in_cells && !have_scalars;  // the first array of point data
      read_scalars(tokens, arrays, path, in_cells ? cells.count : m.positions.size(), wanted, m.scalars);
      have_scalars = have_scalars || wanted;
    } else if (word == "FIELD" || word == "VECTORS" || word == "NORMALS" || word == "TENSORS" ||
               word == "TEXTURE_COORDINATES") {
      break;  // nothing more this reader needs
    } else {
      throw tokens.error("unexpected '" + word + "'");
    }
  }
  if (!have_scalars) throw input_error(path, "no POINT_DATA SCALARS: the scalar to render is missing");
  add_cells(cells, path, m);
  finish_tet_mesh(m, path);
  return m;
}

}  // namespace pvr
