#include "pvr/io/tin_writer.hpp"

#include "pvr/core/error.hpp"
#include "pvr/core/file_names.hpp"

namespace pvr {

TinWriter::TinWriter(const std::string& path, const HeightField& dem, bool georef)
    : dem_(dem), path_(path), georef_(georef) {
  const std::string ext = file_extension(path);
  if (ext == ".obj") format_ = Format::Obj;
  else if (ext == ".ply") format_ = Format::Ply;
  else if (ext == ".off") format_ = Format::Off;
  else throw InputError(path + ": unknown TIN format '" + ext + "', expected .obj, .ply or .off");
  create_parent_directory(path);
  main_ = std::fopen(format_ == Format::Obj ? path.c_str() : (path + ".vertices.tmp").c_str(), "w");
  if (format_ != Format::Obj) faces_ = std::fopen((path + ".faces.tmp").c_str(), "w");
  if (!main_ || (format_ != Format::Obj && !faces_)) throw Error(path + ": cannot write TIN file");
  if (format_ == Format::Obj) std::fprintf(main_, "# PVR TIN of %s\n", dem.description.c_str());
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

std::size_t TinWriter::vertex(glm::ivec2 p) {
  const std::uint64_t key = (std::uint64_t(std::uint32_t(p.x)) << 32) | std::uint32_t(p.y);
  const auto [it, inserted] = ids_.emplace(key, ids_.size());
  if (inserted) {
    const double x = georef_ ? dem_.x0 + p.x * dem_.dx : p.x;
    const double y = georef_ ? dem_.y0 - p.y * dem_.dy : p.y;
    std::fprintf(main_, format_ == Format::Obj ? "v %.17g %.17g %.17g\n" : "%.17g %.17g %.17g\n", x, y,
                 dem_.at(p.x, p.y));
  }
  return it->second;
}

void TinWriter::add_triangle(glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) {
  const std::size_t i = vertex(a), j = vertex(b), k = vertex(c);
  if (format_ == Format::Obj) std::fprintf(main_, "f %zu %zu %zu\n", i + 1, j + 1, k + 1);
  else std::fprintf(faces_, "3 %zu %zu %zu\n", i, j, k);
  ++triangles_;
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
    std::fprintf(out, "ply\nformat ascii 1.0\ncomment PVR TIN of %s\nelement vertex %zu\nproperty double x\n"
                      "property double y\nproperty double z\nelement face %zu\nproperty list uchar int vertex_indices\n"
                      "end_header\n", dem_.description.c_str(), ids_.size(), triangles_);
  } else {
    std::fprintf(out, "OFF\n%zu %zu 0\n", ids_.size(), triangles_);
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
