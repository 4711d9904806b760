#include "pvr/io/time_series.hpp"

#include <glob.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "pvr/core/error.hpp"
#include "pvr/core/file_names.hpp"
#include "pvr/core/frame_path.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/io/vtk_xml_file.hpp"
#include "pvr/io/xdmf_file.hpp"

namespace pvr {

const char* const kTimeSeriesHelp =
    "a time series: run/step_%04d.vti (printf), 'run/step_*.vti' (glob), a ParaView .pvd, a VTK .series or an "
    "XDMF temporal collection";

namespace fs = std::filesystem;

namespace {

// Where the first integer conversion of a printf pattern is: [begin, end), or npos.
std::pair<std::size_t, std::size_t> conversion_of(const std::string& pattern) {
  for (auto c = next_frame_conversion(pattern); c; c = next_frame_conversion(pattern, c->end))
    if (c->integer) return {c->begin, c->end};
  return {std::string::npos, std::string::npos};
}

bool has_glob(const std::string& spec) { return spec.find_first_of("*?[") != std::string::npos; }

std::string parent_of(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  return dir.empty() ? "." : dir.string();
}

// A step file named by a collection: relative to the collection's folder.
std::string beside(const std::string& collection, const std::string& file) {
  const fs::path p(file);
  return p.is_absolute() ? p.lexically_normal().string()
                         : (fs::path(collection).parent_path() / p).lexically_normal().string();
}

// The number a step's name ends with (its last run of digits), for globs' order.
std::optional<long long> last_number(const std::string& name) {
  std::size_t end = name.size();
  while (end > 0 && !std::isdigit(static_cast<unsigned char>(name[end - 1]))) --end;
  if (end == 0) return std::nullopt;
  std::size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(name[begin - 1]))) --begin;
  return parse_integer(name.substr(begin, std::min<std::size_t>(end - begin, 18)));
}

TimeSeries read_pattern(const std::string& spec) {
  const auto [begin, end] = conversion_of(spec);
  validate_frame_pattern(spec, 2);  // one integer conversion, no other
  const std::string dir = parent_of(spec);
  if (spec.find('/', begin) != std::string::npos)
    throw InputError(spec + ": the step number must be in the file's name, not in a folder's");
  const std::string name = fs::path(spec).filename().string();
  // The name's conversion, as a regular expression of digits; a name counts when
  // the pattern prints it back from its number (so step_1 and step_01 are not both %d).
  const std::size_t name_at = spec.size() - name.size();
  std::string expr;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name_at + i == begin) {
      expr += "(-?[0-9]+)";
      i += end - begin - 1;
    } else if (name[i] == '%' && i + 1 < name.size() && name[i + 1] == '%') {
      expr += "%";
      ++i;
    } else if (std::isalnum(static_cast<unsigned char>(name[i]))) {
      expr += name[i];
    } else {
      expr += std::string("\\") + name[i];
    }
  }
  const std::regex re(expr);
  std::map<long long, std::string> found;
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) throw input_error(spec, "cannot list the folder " + dir + " for the steps: " + ec.message());
  for (const fs::directory_entry& e : it) {
    const std::string file = e.path().filename().string();
    std::smatch m;
    if (!std::regex_match(file, m, re)) continue;
    const auto n = parse_integer(m[1].str());
    if (!n) continue;
    const std::string path = format_frame_path(spec, int(*n));
    if (fs::path(path).filename() == file) found.emplace(*n, path);
  }
  if (found.empty()) throw input_error(spec, "the pattern matches no file in " + dir);
  TimeSeries s{spec, "printf pattern", {}};
  // The numbers go up by one stride; a gap is a missing step.
  const long long first = found.begin()->first;
  const long long stride = found.size() > 1 ? std::next(found.begin())->first - first : 1;
  long long expected = first;
  for (const auto& [n, path] : found) {
    if (n != expected) {
      throw input_error(format_frame_path(spec, int(expected)),
                        "missing: the steps of " + spec + " go from " + std::to_string(first) + " by " +
                            std::to_string(stride) + ", and the next one found is " + path);
    }
    s.steps.push_back({double(n), {path}});
    expected += stride;
  }
  return s;
}

TimeSeries read_glob(const std::string& spec) {
  glob_t g{};
  const int rc = ::glob(spec.c_str(), GLOB_NOSORT, nullptr, &g);
  std::vector<std::string> paths;
  for (std::size_t i = 0; rc == 0 && i < g.gl_pathc; ++i) paths.emplace_back(g.gl_pathv[i]);
  globfree(&g);
  if (paths.empty()) throw input_error(spec, "the glob matches no file");
  std::vector<std::pair<long long, std::string>> numbered;
  for (const std::string& p : paths) {
    const auto n = last_number(fs::path(p).stem().string());
    if (!n) throw input_error(p, "matches " + spec + " but holds no step number in its name");
    numbered.emplace_back(*n, p);
  }
  std::sort(numbered.begin(), numbered.end());
  TimeSeries s{spec, "glob", {}};
  for (std::size_t i = 0; i < numbered.size(); ++i) {
    if (i > 0 && numbered[i].first == numbered[i - 1].first) {
      throw input_error(numbered[i].second,
                        "has the same step number as " + numbered[i - 1].second + " (both match " + spec + ")");
    }
    s.steps.push_back({double(numbered[i].first), {numbered[i].second}});
  }
  return s;
}

void require_file(const std::string& collection, const std::string& file, const std::string& where) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw input_error(collection, where + ": names " + file + ", which is missing");
}

TimeSeries read_pvd(const std::string& spec) {
  const VtkXmlFile f(spec, {"Collection"});
  std::map<double, std::map<long long, std::string>> steps;  // time -> part -> file
  for (pugi::xml_node d : f.dataset().children("DataSet")) {
    const std::string file = beside(spec, f.attribute(d, "file"));
    double time = 0;
    if (d.attribute("timestep")) {
      const auto t = parse_finite_real(d.attribute("timestep").value());
      if (!t) throw f.error(d, std::string("timestep \"") + d.attribute("timestep").value() + "\" is not a number");
      time = *t;
    }
    long long part = 0;
    if (d.attribute("part")) {
      const auto p = parse_integer(d.attribute("part").value());
      if (!p || *p < 0)
        throw f.error(d, std::string("part \"") + d.attribute("part").value() + "\" is not a part number");
      part = *p;
    }
    auto& parts = steps[time];
    if (!parts.emplace(part, file).second) {
      throw f.error(d, "timestep " + format_real(time) + " lists part " + std::to_string(part) + " twice");
    }
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) throw f.error(d, "names " + file + ", which is missing");
  }
  if (steps.empty()) throw f.error(f.dataset(), "no <DataSet> element");
  TimeSeries s{spec, "ParaView collection", {}};
  for (const auto& [time, parts] : steps) {
    TimeStep step{time, {}};
    for (const auto& [part, file] : parts) step.files.push_back(file);
    s.steps.push_back(std::move(step));
  }
  return s;
}

TimeSeries read_series_json(const std::string& spec) {
  std::ifstream in(spec, std::ios::binary);
  if (!in) throw input_error(spec, "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw input_error_at_offset(spec, e.byte, "not valid JSON: " + std::string(e.what()));
  }
  if (!doc.is_object() || !doc.contains("files") || !doc["files"].is_array()) {
    throw input_error(spec,
                      "expected {\"file-series-version\": \"1.0\", \"files\": [{\"name\": ..., \"time\": ...}, ...]}");
  }
  TimeSeries s{spec, "VTK .series", {}};
  const auto& files = doc["files"];
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto& e = files[i];
    const std::string where = "files[" + std::to_string(i) + "]";
    if (!e.is_object() || !e.contains("name") || !e["name"].is_string())
      throw input_error(spec, where + ": expected {\"name\": FILE, \"time\": T}");
    double time = double(i);
    if (e.contains("time")) {
      if (!e["time"].is_number() || !std::isfinite(e["time"].get<double>()))
        throw input_error(spec, where + ": \"time\" is not a finite number");
      time = e["time"].get<double>();
    }
    if (!s.steps.empty() && !(time > s.steps.back().time)) {
      throw input_error(spec, where + ": time " + format_real(time) + " does not follow " +
                                  format_real(s.steps.back().time) + ": times must increase");
    }
    const std::string file = beside(spec, e["name"].get<std::string>());
    require_file(spec, file, where);
    s.steps.push_back({time, {file}});
  }
  if (s.steps.empty()) throw input_error(spec, "\"files\" is empty");
  return s;
}

}  // namespace

std::string TimeStep::describe() const {
  if (grid >= 0) return files.at(0) + " (grid " + std::to_string(grid) + ")";
  if (files.size() == 1) return files[0];
  return files.empty() ? "(no file)" : files[0] + " and " + std::to_string(files.size() - 1) + " more parts";
}

bool is_time_series(const std::string& spec) {
  if (spec.rfind("gen:", 0) == 0) return false;
  const std::string ext = file_extension(spec);
  if (ext == ".pvd" || ext == ".series") return true;
  if (is_xdmf_file(spec)) return is_xdmf_series(spec);
  return conversion_of(spec).first != std::string::npos || has_glob(spec);
}

TimeSeries read_time_series(const std::string& spec) {
  const std::string ext = file_extension(spec);
  if (ext == ".pvd") return read_pvd(spec);
  if (ext == ".series") return read_series_json(spec);
  if (is_xdmf_file(spec)) {
    const XdmfFile f(spec);
    TimeSeries s{spec, "XDMF temporal collection", {}};
    for (std::size_t i = 0; i < f.grids().size(); ++i) s.steps.push_back({f.grids()[i].time, {spec}, int(i)});
    return s;
  }
  if (conversion_of(spec).first != std::string::npos) return read_pattern(spec);
  if (has_glob(spec)) return read_glob(spec);
  throw input_error(spec, std::string("not a time series: expected ") + kTimeSeriesHelp);
}

TimeStep selected_step(const std::string& spec, const TimeSelection& selection) {
  const TimeSeries series = read_time_series(spec);
  const std::vector<std::size_t> steps = select_steps(series, selection);
  if (steps.size() != 1) {
    throw InputError(spec + ": " + std::to_string(steps.size()) + " steps selected where one step is read");
  }
  return series.steps[steps[0]];
}

std::vector<std::size_t> select_steps(const TimeSeries& series, const TimeSelection& selection) {
  std::vector<double> times;
  for (const TimeStep& s : series.steps) times.push_back(s.time);
  return selection.select(times, series.spec);
}

}  // namespace pvr
