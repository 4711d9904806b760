#pragma once
// One VTK XML file (.vti .vtu .pvti .pvtu, docs/formats.md): the XML parsed with
// pugixml, the raw appended block located, and <DataArray> payloads decoded —
// ascii, binary (base64) or appended (raw or base64); header_type UInt32 or
// UInt64; vtkZLibDataCompressor or no compressor; either byte order. Every
// count and length is checked against what the file holds before anything is
// allocated, and every failure names the file, the element and its byte offset.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "pvr/core/error.hpp"

namespace pvr {

class VtkXmlFile {
 public:
  // Reads and parses `path`; the root must be <VTKFile type="TYPE"> with TYPE one
  // of `types` (e.g. {"ImageData"}), and its dataset element <TYPE> must be there.
  VtkXmlFile(const std::string& path, const std::vector<std::string>& types);
  VtkXmlFile(const VtkXmlFile&) = delete;
  VtkXmlFile& operator=(const VtkXmlFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& type() const { return type_; }
  pugi::xml_node dataset() const { return dataset_; }  // <ImageData>, <PUnstructuredGrid>, ...
  std::uint64_t file_bytes() const { return bytes_.size(); }

  // A required attribute, or a required child element: an error naming `node` when missing.
  std::string attribute(pugi::xml_node node, const char* name) const;
  pugi::xml_node child(pugi::xml_node node, const char* name) const;
  // An attribute holding exactly `n` whitespace-separated numbers.
  std::vector<double> reals(pugi::xml_node node, const char* name, std::size_t n) const;
  std::vector<long long> integers(pugi::xml_node node, const char* name, std::size_t n) const;
  // NumberOfComponents (1 when absent), checked to be 1..64.
  int components(pugi::xml_node array) const;
  // Checks that the array's type attribute names a number type VTK writes.
  void check_number_type(pugi::xml_node array) const;
  // The array to render among the <DataArray>s (or <PDataArray>s: `element`) of
  // a point-data element: `wanted` by name, else the active scalars (its
  // Scalars attribute), else the first one-component array but vtkGhostType;
  // one component and a number type, or an error listing the arrays.
  pugi::xml_node scalar_array(pugi::xml_node point_data, const char* element, const std::string& wanted) const;

  // Decodes <DataArray> `array` holding exactly `values` numbers (tuples x
  // components) into `out`. Floats must be finite and, for T = float, fit a float.
  template <class T>
  void read_array(pugi::xml_node array, std::uint64_t values, std::vector<T>& out) const;

  // "FILE: offset N: <DataArray Name="x">: WHAT"
  InputError error(pugi::xml_node at, const std::string& what) const;

 private:
  struct Payload;
  Payload payload(pugi::xml_node array, std::uint64_t data_bytes) const;
  std::vector<std::uint8_t> inflate_blocks(pugi::xml_node array, const Payload& p, std::uint64_t data_bytes,
                                           std::uint64_t& header_bytes) const;

  std::string path_;
  std::vector<std::uint8_t> bytes_;
  pugi::xml_document doc_;
  std::string type_;
  pugi::xml_node dataset_;
  bool big_endian_ = false;
  int header_word_ = 4;  // bytes: UInt32 or UInt64
  bool zlib_ = false;
  // The appended block: where its data starts (after '_'), and whether it is base64.
  std::optional<std::uint64_t> appended_start_;
  bool appended_base64_ = false;
  std::uint64_t appended_end_ = 0;  // where the appended text ends (base64: before "</AppendedData")
};

// "<DataArray Name="density">" for messages.
std::string describe_element(pugi::xml_node node);

}  // namespace pvr
