#include "pvr/io/xdmf_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "pvr/core/file_names.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/io/binary_data.hpp"

namespace pvr {
namespace {

std::vector<long long> integers_of(const std::string& text) {
  std::vector<long long> out;
  std::istringstream in(text);
  for (std::string w; in >> w;) {
    const auto v = parse_integer(w);
    if (!v) return {};
    out.push_back(*v);
  }
  return out;
}

// An HDF5 handle closed when it goes out of scope.
struct H5Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~H5Handle() {
    if (id >= 0) close(id);
  }
};

}  // namespace

long long XdmfDataItem::count() const {
  long long n = 1;
  for (long long d : dims) n *= d;
  return n;
}

InputError XdmfFile::error(std::ptrdiff_t offset, const std::string& what) const {
  return input_error_at_offset(path_, std::uint64_t(std::max<std::ptrdiff_t>(offset, 0)), what);
}

XdmfFile::XdmfFile(const std::string& path) : path_(path) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  const pugi::xml_parse_result parsed = doc_.load_buffer(bytes.data(), bytes.size());
  if (!parsed) throw error(parsed.offset, std::string("not well-formed XML: ") + parsed.description());
  const pugi::xml_node domain = doc_.child("Xdmf").child("Domain");
  if (!domain) throw input_error(path, "not an XDMF file: expected <Xdmf><Domain>");
  const pugi::xml_node top = domain.child("Grid");
  if (!top) throw error(domain.offset_debug(), "<Domain> holds no <Grid>");
  const std::string type = top.attribute("GridType").value();
  if (type == "Collection") {
    if (std::string(top.attribute("CollectionType").value()) != "Temporal")
      throw error(top.offset_debug(), "a Collection grid must be CollectionType=\"Temporal\" (a time series)");
    temporal_ = true;
    for (pugi::xml_node g : top.children("Grid")) grids_.push_back(read_grid(g));
    if (grids_.empty()) throw error(top.offset_debug(), "the temporal collection holds no <Grid>");
    std::stable_sort(grids_.begin(), grids_.end(),
                     [](const XdmfGrid& a, const XdmfGrid& b) { return a.time < b.time; });
    for (std::size_t i = 1; i < grids_.size(); ++i) {
      if (!(grids_[i].time > grids_[i - 1].time))
        throw error(grids_[i].offset, "two grids of the collection have the time " + format_real(grids_[i].time));
    }
  } else {
    grids_.push_back(read_grid(top));
  }
}

pugi::xml_node XdmfFile::part(pugi::xml_node grid, const char* name) const {
  if (pugi::xml_node n = grid.child(name)) return n;
  // dolfinx writes a step's mesh once and includes it in the others:
  // <xi:include xpointer="xpointer(/Xdmf/Domain/Grid[...]/*[self::Topology or self::Geometry])"/>.
  for (pugi::xml_node inc : grid.children("xi:include")) {
    std::string x = inc.attribute("xpointer").value();
    if (x.rfind("xpointer(", 0) != 0 || x.back() != ')')
      throw error(inc.offset_debug(), "xi:include: expected xpointer=\"xpointer(XPATH)\"");
    x = x.substr(9, x.size() - 10);
    try {
      for (const pugi::xpath_node& found : doc_.select_nodes(x.c_str()))
        if (std::string(found.node().name()) == name) return found.node();
    } catch (const pugi::xpath_exception& e) {
      throw error(inc.offset_debug(), std::string("xi:include: the xpointer is not XPath: ") + e.what());
    }
  }
  return {};
}

XdmfDataItem XdmfFile::read_item(pugi::xml_node item) const {
  if (!item || std::string(item.name()) != "DataItem") throw error(item.offset_debug(), "expected a <DataItem>");
  XdmfDataItem d;
  d.offset = item.offset_debug();
  d.dims = integers_of(item.attribute("Dimensions").value());
  if (d.dims.empty() || std::any_of(d.dims.begin(), d.dims.end(), [](long long v) { return v < 1 || v > (1ll << 40); }))
    throw error(d.offset, std::string("<DataItem> Dimensions \"") + item.attribute("Dimensions").value() +
                              "\": expected positive integers");
  d.format = item.attribute("Format") ? item.attribute("Format").value() : "XML";
  if (d.format != "HDF" && d.format != "XML")
    throw error(d.offset, "<DataItem> Format \"" + d.format + "\" is not read: HDF or XML");
  d.text = item.text().get();
  return d;
}

XdmfGrid XdmfFile::read_grid(pugi::xml_node grid) const {
  XdmfGrid g;
  g.offset = grid.offset_debug();
  g.name = grid.attribute("Name").value();
  if (pugi::xml_node t = grid.child("Time")) {
    const auto v = parse_finite_real(t.attribute("Value").value());
    if (!v)
      throw error(t.offset_debug(), std::string("<Time Value=\"") + t.attribute("Value").value() + "\">: not a number");
    g.time = *v;
  }
  const pugi::xml_node topology = part(grid, "Topology");
  const pugi::xml_node geometry = part(grid, "Geometry");
  if (!topology || !geometry) throw error(g.offset, "<Grid Name=\"" + g.name + "\"> has no <Topology> or <Geometry>");
  g.topology = topology.attribute("TopologyType") ? topology.attribute("TopologyType").value()
                                                  : topology.attribute("Type").value();
  const std::string geo = geometry.attribute("GeometryType") ? geometry.attribute("GeometryType").value()
                                                             : geometry.attribute("Type").value();
  if (g.regular()) {
    const std::vector<long long> d = integers_of(topology.attribute("Dimensions").value());
    if (d.size() != 3 || std::any_of(d.begin(), d.end(), [](long long v) { return v < 2 || v > (1 << 20); }))
      throw error(topology.offset_debug(),
                  "a " + g.topology + "'s Dimensions must be 3 point counts (Z Y X), each 2 or more");
    g.dims = {int(d[2]), int(d[1]), int(d[0])};
    std::vector<pugi::xml_node> items;
    for (pugi::xml_node i : geometry.children("DataItem")) items.push_back(i);
    if (g.topology == "3DCoRectMesh") {
      if (geo != "ORIGIN_DXDYDZ" || items.size() != 2)
        throw error(geometry.offset_debug(), "a 3DCoRectMesh's geometry must be ORIGIN_DXDYDZ (two DataItems)");
      const std::vector<double> o = values(read_item(items[0]), 3, "the origin"),
                                s = values(read_item(items[1]), 3, "the spacing");
      g.origin = {o[2], o[1], o[0]};
      g.spacing = {s[2], s[1], s[0]};
    } else {
      if (geo != "VXVYVZ" || items.size() != 3)
        throw error(geometry.offset_debug(), "a 3DRectMesh's geometry must be VXVYVZ (three DataItems)");
      for (int a = 0; a < 3; ++a) {
        const std::vector<double> v = values(read_item(items[std::size_t(a)]), g.dims[a], "the coordinates");
        const double step = (v.back() - v.front()) / double(v.size() - 1);
        for (std::size_t i = 1; i < v.size(); ++i) {
          if (!(std::abs(v[i] - v[i - 1] - step) <= 1e-6 * std::abs(step)) || !(step > 0))
            throw error(
                items[std::size_t(a)].offset_debug(),
                "a 3DRectMesh is rendered when its coordinates are evenly spaced and increasing; these are not");
        }
        g.origin[a] = v.front();
        g.spacing[a] = step;
      }
    }
  } else if (g.topology == "Tetrahedron" || g.topology == "Hexahedron" || g.topology == "Wedge" ||
             g.topology == "Pyramid" || g.topology == "Mixed") {
    const auto n = parse_integer(topology.attribute("NumberOfElements").value());
    g.connectivity = read_item(topology.child("DataItem"));
    g.elements = n ? *n : (g.topology == "Mixed" ? -1 : g.connectivity.dims.front());
    if (geo != "XYZ")
      throw error(geometry.offset_debug(), "an unstructured grid's geometry must be XYZ, not \"" + geo + "\"");
    g.points = read_item(geometry.child("DataItem"));
    if (g.points.count() % 3) throw error(g.points.offset, "XYZ points: the count is not a multiple of 3");
  } else {
    throw error(topology.offset_debug(), "TopologyType \"" + g.topology +
                                             "\" is not read: 3DCoRectMesh, 3DRectMesh, Tetrahedron, Hexahedron, "
                                             "Wedge, Pyramid or Mixed");
  }
  for (pugi::xml_node a : grid.children("Attribute")) {
    XdmfAttribute attr;
    attr.name = a.attribute("Name").value();
    attr.center = a.attribute("Center") ? a.attribute("Center").value() : "Node";
    const std::string type = a.attribute("AttributeType") ? a.attribute("AttributeType").value() : "Scalar";
    if (type != "Scalar") continue;  // vectors and tensors are not rendered
    attr.data = read_item(a.child("DataItem"));
    g.attributes.push_back(std::move(attr));
  }
  return g;
}

const XdmfAttribute& XdmfFile::scalar(const XdmfGrid& grid, const std::string& wanted) const {
  std::string names;
  for (const XdmfAttribute& a : grid.attributes) {
    if ((wanted.empty() || a.name == wanted) && a.center == "Node") return a;
    names += (names.empty() ? "" : ", ") + a.name + " (" + a.center + ")";
  }
  throw error(grid.offset, (wanted.empty() ? std::string("no node-centred scalar attribute")
                                           : "no node-centred scalar attribute \"" + wanted + "\"") +
                               " in grid \"" + grid.name + "\"; it has: " + (names.empty() ? "none" : names));
}

std::vector<double> XdmfFile::values(const XdmfDataItem& item, long long count, const std::string& what) const {
  if (item.count() != count) {
    throw error(item.offset, what + ": the DataItem's Dimensions hold " + std::to_string(item.count()) +
                                 " values where " + std::to_string(count) + " are needed");
  }
  std::vector<double> out;
  if (item.format == "XML") {
    std::istringstream in(item.text);
    for (std::string w; in >> w;) {
      const auto v = parse_finite_real(w);
      if (!v) throw error(item.offset, what + ": \"" + w + "\" is not a finite number");
      out.push_back(*v);
    }
    if ((long long)out.size() != count)
      throw error(item.offset,
                  what + ": " + std::to_string(out.size()) + " numbers where " + std::to_string(count) + " are needed");
    return out;
  }
  // HDF: "file.h5:/path/to/dataset", the file beside the XDMF file.
  std::string text = item.text;
  text.erase(0, text.find_first_not_of(" \t\r\n"));
  text.erase(text.find_last_not_of(" \t\r\n") + 1);
  const auto colon = text.find(":/");
  if (colon == std::string::npos)
    throw error(item.offset, what + ": expected FILE.h5:/DATASET, found \"" + text + "\"");
  std::filesystem::path file = text.substr(0, colon);
  if (file.is_relative()) file = std::filesystem::path(path_).parent_path() / file;
  const std::string dataset = text.substr(colon + 1), where = file.string() + ":" + dataset;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are ours to report, not HDF5's to print
  const H5Handle f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (f.id < 0)
    throw input_error(file.string(), "cannot open it as an HDF5 file (" + what + ", named by " + path_ + ")");
  const H5Handle d{H5Dopen2(f.id, dataset.c_str(), H5P_DEFAULT), H5Dclose};
  if (d.id < 0) throw input_error(where, "no such HDF5 dataset (" + what + ", named by " + path_ + ")");
  const H5Handle space{H5Dget_space(d.id), H5Sclose};
  const H5Handle type{H5Dget_type(d.id), H5Tclose};
  const H5T_class_t kind = H5Tget_class(type.id);
  if (kind != H5T_INTEGER && kind != H5T_FLOAT)
    throw input_error(where, "an HDF5 dataset of " + what + " must hold integers or floats");
  const hssize_t n = H5Sget_simple_extent_npoints(space.id);
  if (n != count) {
    throw input_error(where, "the HDF5 dataset holds " + std::to_string(n) + " values where " + path_ + " says " +
                                 std::to_string(count) + " (" + what + ")");
  }
  out.resize(std::size_t(count));
  if (H5Dread(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    throw input_error(where, "the HDF5 dataset could not be read (" + what + ")");
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!std::isfinite(out[i])) throw input_error(where, what + ": value " + std::to_string(i) + " is not finite");
  return out;
}

bool is_xdmf_file(const std::string& path) {
  const std::string ext = file_extension(path);
  return ext == ".xdmf" || ext == ".xmf";
}

bool is_xdmf_series(const std::string& path) {
  if (!is_xdmf_file(path)) return false;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;  // the reader says what is wrong
  return XdmfFile(path).temporal();
}

}  // namespace pvr
