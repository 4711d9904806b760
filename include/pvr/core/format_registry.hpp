#pragma once
// One registry per kind of data (volumes, meshes, DEMs, transfer functions):
// each format is one row, with what names it (extensions, or what its file
// starts with), its reader, what it can hold besides one field (named arrays,
// pieces read in place, time steps) and its help. Dispatch by file name, the
// "unknown format" errors, `pvr --help` and the GUI's file chooser all read the
// rows (DESIGN: "each format is one row of a registry per data kind").
#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "pvr/core/error.hpp"
#include "pvr/core/file_names.hpp"

namespace pvr {

// What a format holds besides one scalar field on one grid or mesh.
enum FormatHolds : unsigned {
  kHoldsArrays = 1u,     // several named arrays (--array picks one)
  kHoldsPieces = 2u,     // pieces in files of their own (read in place under mpirun)
  kHoldsTimeSteps = 4u,  // a series of time steps
};

template <class Data>
struct Format {
  std::string name;                     // "VolVis SLC"
  std::vector<std::string> extensions;  // lower case with the dot: {".nrrd", ".nhdr"}; empty: by claims alone
  std::string help;                     // one line: what it is, what is read of it
  unsigned holds = 0;                   // FormatHolds
  // Reads the file (`array`: the one to render, for formats that hold several).
  std::function<Data(const std::string& path, const std::string& array)> read;
  // When set, the file is this format's only if this says so (a "gen:" spec,
  // an inline list, a file without an extension of its own).
  std::function<bool(const std::string& spec)> claims;
  // When set, whether a file of this format is this kind of data at all, where
  // another kind shares the extension (legacy .vtk: meshes and volumes); the header decides.
  std::function<bool(const std::string& spec)> owns;

  bool matches(const std::string& spec) const {
    if (!extensions.empty() &&
        std::find(extensions.begin(), extensions.end(), file_extension(spec)) == extensions.end())
      return false;
    return !claims || claims(spec);
  }
  // "VolVis SLC (.slc)".
  std::string title() const {
    std::string ext;
    for (const std::string& e : extensions) {
      if (!ext.empty()) ext += ' ';
      ext += e;
    }
    return ext.empty() ? name : name + " (" + ext + ")";
  }
};

template <class Data>
class FormatRegistry {
 public:
  // `kind`: "volume", "mesh", ...; `also`: what may be named besides files, for messages ("gen:blobs:SIZE").
  FormatRegistry(std::string kind, std::vector<Format<Data>> formats, std::string also = "")
      : kind_(std::move(kind)), also_(std::move(also)), formats_(std::move(formats)) {}

  const std::vector<Format<Data>>& formats() const { return formats_; }
  const std::string& kind() const { return kind_; }

  // The first format whose row matches the spec; null when none does.
  const Format<Data>* find(const std::string& spec) const {
    for (const Format<Data>& f : formats_)
      if (f.matches(spec)) return &f;
    return nullptr;
  }
  // Whether the spec is data of this kind: a format matches and owns it.
  bool owns(const std::string& spec) const {
    const Format<Data>* f = find(spec);
    return f && (!f->owns || f->owns(spec));
  }
  // Throws InputError "SPEC: unknown volume format '.x', expected .slc, ... or gen:blobs:SIZE".
  const Format<Data>& require(const std::string& spec) const {
    if (const Format<Data>* f = find(spec)) return *f;
    throw input_error(spec, "unknown " + kind_ + " format '" + file_extension(spec) + "', expected " + choices());
  }
  // Reads `spec` with its format; an array is refused by formats that hold one field only.
  Data read(const std::string& spec, const std::string& array = "") const {
    const Format<Data>& f = require(spec);
    if (!array.empty() && !(f.holds & kHoldsArrays)) {
      throw input_error(spec, "--array picks one of the arrays of " + holding(kHoldsArrays) + " files; a " + f.name +
                                  " holds one field");
    }
    return f.read(spec, array);
  }

  // Every extension, in the rows' order: {".slc", ".nrrd", ...}.
  std::vector<std::string> extensions() const {
    std::vector<std::string> out;
    for (const Format<Data>& f : formats_)
      for (const std::string& e : f.extensions)
        if (std::find(out.begin(), out.end(), e) == out.end()) out.push_back(e);
    return out;
  }
  // ".slc .nrrd .nhdr ...", for help texts.
  std::string extension_list() const {
    std::string text;
    for (const std::string& e : extensions()) {
      if (!text.empty()) text += ' ';
      text += e;
    }
    return text;
  }
  // ".slc, .nrrd, .nhdr, ... or gen:blobs:SIZE".
  std::string choices() const {
    std::vector<std::string> items = extensions();
    if (!also_.empty()) items.push_back(also_);
    std::string text;
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (i > 0) text += i + 1 == items.size() ? " or " : ", ";
      text += items[i];
    }
    return text;
  }
  // The formats holding `what`, for messages: "VTK XML image (.vti), VTK XML parallel image (.pvti)".
  std::string holding(unsigned what) const {
    std::string text;
    for (const Format<Data>& f : formats_)
      if (f.holds & what) {
        if (!text.empty()) text += ", ";
        text += f.title();
      }
    return text;
  }

 private:
  std::string kind_, also_;
  std::vector<Format<Data>> formats_;
};

}  // namespace pvr
