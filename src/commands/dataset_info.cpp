#include "pvr/commands/dataset_info.hpp"

#include <sstream>

#include "pvr/core/file_names.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/io/time_series.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/io/vtk_xml_file.hpp"
#include "pvr/io/xdmf_file.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "pvr/irregular/mesh/mesh_source.hpp"

namespace pvr {
namespace {

bool is_vtk_xml(const std::string& path) {
  const std::string ext = file_extension(path);
  return ext == ".vti" || ext == ".pvti" || ext == ".vtu" || ext == ".pvtu";
}

// The point-data arrays a VTK XML file lists: name, type, components.
nlohmann::json vtk_point_arrays(const std::string& path) {
  const VtkXmlFile f(path, {"ImageData", "PImageData", "UnstructuredGrid", "PUnstructuredGrid"});
  const bool parallel = f.type().front() == 'P';
  pugi::xml_node data = parallel ? f.dataset().child("PPointData") : f.dataset().child("Piece").child("PointData");
  nlohmann::json arrays = nlohmann::json::array();
  for (pugi::xml_node a : data.children(parallel ? "PDataArray" : "DataArray")) {
    arrays.push_back({{"name", a.attribute("Name").value()},
                      {"type", a.attribute("type").value()},
                      {"components", a.attribute("NumberOfComponents").as_int(1)}});
  }
  return arrays;
}

nlohmann::json describe(const Volume& v) {
  return {{"kind", "volume"},
          {"dims", {v.dims.x, v.dims.y, v.dims.z}},
          {"spacing", {v.spacing.x, v.spacing.y, v.spacing.z}},
          {"voxel_type", voxel_type_name(v.type)},
          {"range", {v.min_value, v.max_value}},
          {"bytes", v.bytes()}};
}

nlohmann::json describe(const TetMesh& m) {
  return {{"kind", "mesh"},
          {"vertices", m.positions.size()},
          {"tetrahedra", m.tets.size()},
          {"components", m.components},
          {"external_faces", m.external_faces},
          {"bounds", {{m.lo.x, m.lo.y, m.lo.z}, {m.hi.x, m.hi.y, m.hi.z}}},
          {"range", {m.scalar_min, m.scalar_max}},
          {"bytes_per_tet", m.bytes_per_tet()}};
}

// One file: its kind, format, what the render reads, and (VTK XML) every array with its range.
nlohmann::json describe_file(const std::string& spec) {
  const bool mesh = is_mesh_dataset(spec);
  const auto read = [&](const std::string& array) {
    return mesh ? describe(load_mesh(spec, array, {})) : describe(read_volume(spec, array));
  };
  nlohmann::json info = read("");
  info["format"] = mesh ? mesh_formats().require(spec).name : volume_formats().require(spec).name;
  if (is_vtk_xml(spec)) {
    nlohmann::json arrays = vtk_point_arrays(spec);
    for (nlohmann::json& a : arrays) {
      if (a["components"] != 1 || a["name"] == "vtkGhostType") continue;
      const std::string name = a["name"];
      a["range"] = read(name)["range"];
    }
    info["arrays"] = arrays;
  }
  if (is_xdmf_file(spec)) {
    // The first grid's attributes, each node scalar with its range.
    const XdmfFile f(spec);
    nlohmann::json arrays = nlohmann::json::array();
    for (const XdmfAttribute& a : f.grids().front().attributes) {
      nlohmann::json entry = {{"name", a.name}, {"center", a.center}, {"components", 1}};
      if (a.center == "Node") entry["range"] = read(a.name)["range"];
      arrays.push_back(entry);
    }
    info["arrays"] = arrays;
  }
  return info;
}

}  // namespace

nlohmann::json dataset_info(const std::string& spec) {
  if (!is_time_series(spec)) {
    nlohmann::json info = describe_file(spec);
    info["dataset"] = spec;
    return info;
  }
  const TimeSeries series = read_time_series(spec);
  const TimeStep& first = series.steps.front();
  // The first step tells the kind, the shape and the arrays (every step must match it).
  nlohmann::json info;
  if (first.files.size() == 1) info = describe_file(first.files[0]);
  else if (is_mesh_dataset(first.files[0])) info = describe(load_mesh_step(first, "", {}));
  else info = describe(read_volume_step(first));
  info["first_step"] = first.describe();
  info["dataset"] = spec;
  info["series"] = series.how;
  nlohmann::json steps = nlohmann::json::array();
  for (std::size_t i = 0; i < series.steps.size(); ++i)
    steps.push_back({{"step", i}, {"time", series.steps[i].time}, {"files", series.steps[i].files}});
  info["steps"] = steps;
  return info;
}

std::string dataset_info_text(const nlohmann::json& info) {
  std::ostringstream out;
  const auto numbers = [](const nlohmann::json& a) {
    std::string s;
    for (const auto& v : a)
      s += (s.empty() ? "" : " x ") + (v.is_number_float() ? format_real(v.get<double>()) : v.dump());
    return s;
  };
  out << info["dataset"].get<std::string>() << ": " << info["kind"].get<std::string>();
  if (info.contains("format")) out << " (" << info["format"].get<std::string>() << ")";
  if (info.contains("series")) out << ", a time series (" << info["series"].get<std::string>() << ")";
  out << "\n";
  if (info.contains("dims")) {
    out << "  dims " << numbers(info["dims"]) << ", spacing " << numbers(info["spacing"]) << ", "
        << info["voxel_type"].get<std::string>() << "\n";
  }
  if (info.contains("tetrahedra")) {
    out << "  " << info["vertices"] << " vertices, " << info["tetrahedra"] << " tetrahedra, " << info["components"]
        << " component(s)\n";
  }
  if (info.contains("range"))
    out << "  scalars rendered: " << format_real(info["range"][0]) << " to " << format_real(info["range"][1]) << "\n";
  if (info.contains("arrays")) {
    for (const auto& a : info["arrays"]) {
      out << "  array " << a["name"].get<std::string>() << ": "
          << (a.contains("type") ? a["type"].get<std::string>() : a["center"].get<std::string>() + "-centred") << ", "
          << a["components"] << " component(s)";
      if (a.contains("range")) out << ", " << format_real(a["range"][0]) << " to " << format_real(a["range"][1]);
      out << "\n";
    }
  }
  if (info.contains("steps")) {
    const auto& steps = info["steps"];
    out << "  " << steps.size() << " time steps, times " << format_real(steps.front()["time"]) << " to "
        << format_real(steps.back()["time"]) << ":\n";
    for (const auto& s : steps) {
      out << "    step " << s["step"] << "  time " << format_real(s["time"]) << "  "
          << s["files"][0].get<std::string>();
      if (s["files"].size() > 1) out << " (+" << s["files"].size() - 1 << " parts)";
      out << "\n";
    }
  }
  return out.str();
}

}  // namespace pvr
