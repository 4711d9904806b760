#pragma once
// XDMF 3 files (docs/formats.md, "XDMF"): the light data in XML (pugixml), the
// heavy data in HDF5 (`file.h5:/path` DataItems, read with the HDF5 library) or
// inline (Format="XML"). A file holds one uniform grid, or a temporal
// collection of them (GridType="Collection" CollectionType="Temporal", each
// grid's <Time Value=>), as FEniCS/dolfinx and many CFD codes write; grids may
// take their topology and geometry from another by xi:include xpointer. What is
// read: 3DCoRectMesh (ORIGIN_DXDYDZ) and uniform 3DRectMesh (VXVYVZ) regular
// grids; Tetrahedron, Hexahedron, Wedge, Pyramid and Mixed unstructured grids
// with XYZ geometry; node-centred scalar attributes. Every error names the file
// and the element's byte offset, or the HDF5 file and dataset.
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <pugixml.hpp>

#include "pvr/core/error.hpp"

namespace pvr {

struct XdmfDataItem {
  std::vector<long long> dims;  // as the file gives them (slowest first)
  std::string format;           // "HDF" or "XML"
  std::string text;             // "file.h5:/path", or the XML values
  std::ptrdiff_t offset = 0;    // in the XDMF file, for messages
  long long count() const;
};

struct XdmfAttribute {
  std::string name, center;
  XdmfDataItem data;
};

struct XdmfGrid {
  std::string name;
  double time = 0;
  std::string topology;  // "3DCoRectMesh", "3DRectMesh", "Tetrahedron", "Hexahedron", "Wedge", "Pyramid", "Mixed"
  // Regular grids: points along x, y, z (the file's Dimensions reversed), origin and spacing.
  glm::ivec3 dims{0};
  glm::dvec3 origin{0}, spacing{1};
  // Unstructured grids: elements, their connectivity and the points.
  long long elements = 0;
  XdmfDataItem connectivity, points;
  std::vector<XdmfAttribute> attributes;
  std::ptrdiff_t offset = 0;

  bool regular() const { return topology == "3DCoRectMesh" || topology == "3DRectMesh"; }
};

class XdmfFile {
 public:
  explicit XdmfFile(const std::string& path);

  const std::string& path() const { return path_; }
  // The uniform grids: one, or a temporal collection's in time order.
  const std::vector<XdmfGrid>& grids() const { return grids_; }
  bool temporal() const { return temporal_; }

  // The attribute to render: `wanted` by name, else the first node-centred
  // scalar; an error listing the attributes otherwise.
  const XdmfAttribute& scalar(const XdmfGrid& grid, const std::string& wanted) const;
  // A DataItem's values, which must be `count` numbers (an HDF5 dataset of
  // that many numeric elements, or as many XML numbers).
  std::vector<double> values(const XdmfDataItem& item, long long count, const std::string& what) const;

  InputError error(std::ptrdiff_t offset, const std::string& what) const;

 private:
  XdmfGrid read_grid(pugi::xml_node grid) const;
  XdmfDataItem read_item(pugi::xml_node item) const;
  // The grid's child `name`, or the one an xi:include xpointer names.
  pugi::xml_node part(pugi::xml_node grid, const char* name) const;

  std::string path_;
  pugi::xml_document doc_;
  std::vector<XdmfGrid> grids_;
  bool temporal_ = false;
};

// Whether `path` is an XDMF file holding a temporal collection (a time series).
bool is_xdmf_series(const std::string& path);
bool is_xdmf_file(const std::string& path);

}  // namespace pvr
