#include "pvr/io/tin_writer.hpp"

#include "pvr/core/error.hpp"
#include "pvr/core/file_names.hpp"

namespace pvr {

TinGrid tin_grid_of(const HeightField& dem) { return {dem.description, dem.x0, dem.y0, dem.dx, dem.dy}; }

TinWriter::TinWriter(const std::string& path, const HeightField& dem, bool georef)
    : dem_(&dem), grid_(tin_grid_of(dem)), path_(path), georef_(georef) {
  open();
}

TinWriter::TinWriter(const std::string& path, TinGrid grid, bool georef)
    : grid_(std::move(grid)), path_(path), georef_(georef) {
  open();
}

void TinWriter::open() {
  const std::string& path = path_;
  const std::string ext = file_extension(path);
  if (ext == ".obj") format_ = Format::Obj;
  else if (ext == ".ply") format_ = Format::Ply;
  else if (ext == ".off") format_ = Format::Off;
  else throw InputError(path + ": unknown TIN format '" + ext + "', expected .obj, .ply or .off");
  create_parent_directory(path);
  main_ = std::fopen(format_ == Format::Obj ? path.c_str() : (path + ".vertices.tmp").c_str(), "w");
  if (format_ != Format::Obj) faces_ = std::fopen((path + ".faces.tmp").c_str(), "w");
  if (!main_ || (format_ != Format::Obj && !faces_)) throw Error(path + ": cannot write TIN file");
  if (format_ == Format::Obj) std::fprintf(main_, "# PVR TIN of %s\n", grid_.description.c_str());
}

TinWriter::~TinWriter() {
  if (closed_) return;
  if (main_) std::fclose(main_);
  if (faces_) std::fclose(faces_);
  if (format_ != Format::Obj) {
    std::remove((path_ + ".vertices.tmp").c_str());
    std::remove((path_ + ".faces.tmp").c_str());
  }
}

void TinWriter::write_vertex(glm::ivec2 p, double height) {
  const double x = georef_ ? grid_.x0 + p.x * grid_.dx : p.x;
  const double y = georef_ ? grid_.y0 - p.y * grid_.dy : p.y;
  std::fprintf(main_, format_ == Format::Obj ? "v %.17g %.17g %.17g\n" : "%.17g %.17g %.17g\n", x, y, height);
}

void TinWriter::write_face(std::size_t i, std::size_t j, std::size_t k) {
  if (format_ == Format::Obj) std::fprintf(main_, "f %zu %zu %zu\n", i + 1, j + 1, k + 1);
  else std::fprintf(faces_, "3 %zu %zu %zu\n", i, j, k);
  ++triangles_;
}

std::size_t TinWriter::vertex(glm::ivec2 p) {
  const std::uint64_t key = (std::uint64_t(std::uint32_t(p.x)) << 32) | std::uint32_t(p.y);
  const auto [it, inserted] = ids_.emplace(key, ids_.size());
  if (inserted) write_vertex(p, dem_->at(p.x, p.y));
  return it->second;
}

void TinWriter::add_triangle(glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) {
  PVR_CHECK(dem_ != nullptr, "TinWriter: triangles of grid points need the DEM");
  const std::size_t i = vertex(a), j = vertex(b), k = vertex(c);
  write_face(i, j, k);
}

void TinWriter::add_vertex(glm::ivec2 grid_point, double height) { given_.push_back({grid_point, height, kUnwritten}); }

void TinWriter::add_indexed_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const std::uint32_t corners[3] = {a, b, c};
  for (std::uint32_t k : corners)  // all checked before anything is written
    if (k >= given_.size())
      throw InputError(path_ + ": triangle " + std::to_string(triangles_) + " uses vertex " + std::to_string(k) +
                       ", but only " + std::to_string(given_.size()) + " were given");
  std::size_t number[3];
  for (int k = 0; k < 3; ++k) {
    GivenVertex& v = given_[corners[k]];
    if (v.number == kUnwritten) {
      v.number = written_of_given_++;
      write_vertex(v.p, v.height);
    }
    number[k] = v.number;
  }
  write_face(number[0], number[1], number[2]);
}

void TinWriter::close() {
  if (closed_) return;
  closed_ = true;
  bool ok = std::ferror(main_) == 0;
  ok = std::fclose(main_) == 0 && ok;
  if (format_ == Format::Obj) {
    if (!ok) throw Error(path_ + ": writing the TIN failed");
    return;
  }
  ok = std::ferror(faces_) == 0 && std::fclose(faces_) == 0 && ok;
  std::FILE* out = std::fopen(path_.c_str(), "w");
  if (!out || !ok) throw Error(path_ + ": writing the TIN failed");
  if (format_ == Format::Ply) {
    std::fprintf(out,
                 "ply\nformat ascii 1.0\ncomment PVR TIN of %s\nelement vertex %zu\nproperty double x\n"
                 "property double y\nproperty double z\nelement face %zu\nproperty list uchar int vertex_indices\n"
                 "end_header\n",
                 grid_.description.c_str(), vertex_count(), triangles_);
  } else {
    std::fprintf(out, "OFF\n%zu %zu 0\n", vertex_count(), triangles_);
  }
  for (const std::string& part : {path_ + ".vertices.tmp", path_ + ".faces.tmp"}) {
    std::FILE* in = std::fopen(part.c_str(), "r");
    if (!in) throw Error(path_ + ": writing the TIN failed");
    char buf[1 << 16];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, in)) > 0) std::fwrite(buf, 1, n, out);
    std::fclose(in);
    std::remove(part.c_str());
  }
  if (std::ferror(out) || std::fclose(out) != 0) throw Error(path_ + ": writing the TIN failed");
}

}  // namespace pvr
