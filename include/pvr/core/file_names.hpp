#pragma once
// A path's extension and stem, for choosing a reader or writer by file name.
#include <cctype>
#include <filesystem>
#include <string>
#include <system_error>

#include "pvr/core/error.hpp"

namespace pvr {

// The path without its extension ("a/b.obj" -> "a/b"; a dot in a folder name is not an extension).
inline std::string file_stem(const std::string& path) {
  const auto dot = path.find_last_of('.'), slash = path.find_last_of('/');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return has_ext ? path.substr(0, dot) : path;
}

// The extension in lower case with its dot (".obj"), or "".
inline std::string file_extension(const std::string& path) {
  std::string ext = path.substr(file_stem(path).size());
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Creates the folder an output file goes into, as image outputs always have;
// throws Error naming the file when it cannot.
inline void create_parent_directory(const std::string& path) {
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(path + ": cannot create directory '" + dir.string() + "': " + ec.message());
}

}  // namespace pvr
