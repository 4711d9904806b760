#include "pvr/io/scalar_type_names.hpp"

#include <map>

#include "pvr/io/header_lines.hpp"

namespace pvr {

std::optional<ScalarType> nrrd_scalar_type(const std::string& name) {
  static const std::map<std::string, ScalarType> names = {
      {"uchar", ScalarType::U8}, {"unsigned char", ScalarType::U8}, {"uint8", ScalarType::U8},
      {"uint8_t", ScalarType::U8}, {"signed char", ScalarType::I8}, {"int8", ScalarType::I8},
      {"int8_t", ScalarType::I8}, {"short", ScalarType::I16}, {"short int", ScalarType::I16},
      {"signed short", ScalarType::I16}, {"signed short int", ScalarType::I16}, {"int16", ScalarType::I16},
      {"int16_t", ScalarType::I16}, {"ushort", ScalarType::U16}, {"unsigned short", ScalarType::U16},
      {"unsigned short int", ScalarType::U16}, {"uint16", ScalarType::U16}, {"uint16_t", ScalarType::U16},
      {"int", ScalarType::I32}, {"signed int", ScalarType::I32}, {"int32", ScalarType::I32},
      {"int32_t", ScalarType::I32}, {"uint", ScalarType::U32}, {"unsigned int", ScalarType::U32},
      {"uint32", ScalarType::U32}, {"uint32_t", ScalarType::U32}, {"float", ScalarType::F32},
      {"double", ScalarType::F64}};
  auto it = names.find(to_lower(trim(name)));
  if (it == names.end()) return std::nullopt;
  return it->second;
}

std::optional<ScalarType> metaimage_scalar_type(const std::string& name) {
  static const std::map<std::string, ScalarType> names = {
      {"MET_UCHAR", ScalarType::U8},   {"MET_CHAR", ScalarType::I8},   {"MET_USHORT", ScalarType::U16},
      {"MET_SHORT", ScalarType::I16},  {"MET_UINT", ScalarType::U32},  {"MET_INT", ScalarType::I32},
      {"MET_FLOAT", ScalarType::F32},  {"MET_DOUBLE", ScalarType::F64}};
  auto it = names.find(trim(name));
  if (it == names.end()) return std::nullopt;
  return it->second;
}

std::optional<ScalarType> vtk_scalar_type(const std::string& name) {
  static const std::map<std::string, ScalarType> names = {
      {"unsigned_char", ScalarType::U8}, {"char", ScalarType::I8},     {"signed_char", ScalarType::I8},
      {"unsigned_short", ScalarType::U16}, {"short", ScalarType::I16}, {"unsigned_int", ScalarType::U32},
      {"int", ScalarType::I32},          {"float", ScalarType::F32},   {"double", ScalarType::F64}};
  auto it = names.find(to_lower(trim(name)));
  if (it == names.end()) return std::nullopt;
  return it->second;
}

}  // namespace pvr
