#include "pvr/io/scalar_type_names.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include "pvr/io/header_lines.hpp"

namespace pvr {
namespace {

struct ScalarTypeSpellings {
  ScalarType type;
  const char* pvr;                // scalar_type_name's
  std::vector<const char*> nrrd;  // lower case
  const char* metaimage;
  std::vector<const char*> vtk;  // lower case
};

const std::array<ScalarTypeSpellings, 8>& spellings() {
  static const std::array<ScalarTypeSpellings, 8> table = {{
      {ScalarType::U8, "uint8", {"uchar", "unsigned char", "uint8", "uint8_t"}, "MET_UCHAR", {"unsigned_char"}},
      {ScalarType::I8, "int8", {"signed char", "int8", "int8_t"}, "MET_CHAR", {"char", "signed_char"}},
      {ScalarType::U16,
       "uint16",
       {"ushort", "unsigned short", "unsigned short int", "uint16", "uint16_t"},
       "MET_USHORT",
       {"unsigned_short"}},
      {ScalarType::I16,
       "int16",
       {"short", "short int", "signed short", "signed short int", "int16", "int16_t"},
       "MET_SHORT",
       {"short"}},
      {ScalarType::U32, "uint32", {"uint", "unsigned int", "uint32", "uint32_t"}, "MET_UINT", {"unsigned_int"}},
      {ScalarType::I32, "int32", {"int", "signed int", "int32", "int32_t"}, "MET_INT", {"int"}},
      {ScalarType::F32, "float32", {"float"}, "MET_FLOAT", {"float"}},
      {ScalarType::F64, "float64", {"double"}, "MET_DOUBLE", {"double"}},
  }};
  return table;
}

template <class Has>
std::optional<ScalarType> find_type(Has has) {
  for (const ScalarTypeSpellings& s : spellings())
    if (has(s)) return s.type;
  return std::nullopt;
}

bool listed(const std::vector<const char*>& names, const std::string& name) {
  return std::any_of(names.begin(), names.end(), [&](const char* n) { return name == n; });
}

}  // namespace

std::string scalar_type_name(ScalarType type) {
  for (const ScalarTypeSpellings& s : spellings())
    if (s.type == type) return s.pvr;
  return "?";
}

std::optional<ScalarType> pvr_scalar_type(const std::string& name) {
  return find_type([&](const ScalarTypeSpellings& s) { return name == s.pvr; });
}

std::optional<ScalarType> nrrd_scalar_type(const std::string& name) {
  const std::string n = to_lower(trim(name));
  return find_type([&](const ScalarTypeSpellings& s) { return listed(s.nrrd, n); });
}

std::optional<ScalarType> metaimage_scalar_type(const std::string& name) {
  const std::string n = trim(name);
  return find_type([&](const ScalarTypeSpellings& s) { return n == s.metaimage; });
}

std::optional<ScalarType> vtk_scalar_type(const std::string& name) {
  const std::string n = to_lower(trim(name));
  return find_type([&](const ScalarTypeSpellings& s) { return listed(s.vtk, n); });
}

}  // namespace pvr
