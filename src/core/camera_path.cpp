#include "pvr/core/camera_path.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <glm/gtc/quaternion.hpp>

#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/core/strings.hpp"

namespace pvr {
namespace {

// The key's view as an orientation: the rotation taking the camera's frame
// (right, up, back) to the world's, and the eye's distance from the center.
glm::dquat orientation(const LookAt& v, double& distance) {
  const glm::dvec3 back = v.eye - v.center;
  distance = glm::length(back);
  const glm::dvec3 z = back / distance;
  const glm::dvec3 x = glm::normalize(glm::cross(v.up, z));
  const glm::dvec3 y = glm::cross(z, x);
  return glm::quat_cast(glm::dmat3(x, y, z));
}

}  // namespace

CameraKey CameraPath::at(double time) const {
  PVR_CHECK(!keys.empty(), "a camera path without keys");
  if (time <= keys.front().time) return keys.front();
  if (time >= keys.back().time) return keys.back();
  const auto after =
      std::upper_bound(keys.begin(), keys.end(), time, [](double t, const CameraKey& k) { return t < k.time; });
  const CameraKey& a = *(after - 1);
  const CameraKey& b = *after;
  if (time == a.time) return a;
  const double s = (time - a.time) / (b.time - a.time);
  double da = 0, db = 0;
  const glm::dquat qa = orientation(a.view, da), qb = orientation(b.view, db);
  const glm::dmat3 frame = glm::mat3_cast(glm::slerp(qa, qb, s));
  CameraKey k;
  k.time = time;
  k.view.center = glm::mix(a.view.center, b.view.center, s);
  k.view.eye = k.view.center + frame[2] * ((1 - s) * da + s * db);
  k.view.up = frame[1];
  k.zoom = std::exp((1 - s) * std::log(a.zoom) + s * std::log(b.zoom));
  return k;
}

double CameraPath::frame_time(int f, int n) const {
  const double t0 = keys.front().time, t1 = keys.back().time;
  return n > 1 ? t0 + (t1 - t0) * double(f) / double(n - 1) : t0;
}

CameraPath read_camera_path(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw input_error(path, "cannot open the camera path");
  CameraPath p;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    if (w.empty()) continue;
    if (w[0] == "frames") {
      const auto n = w.size() == 2 ? parse_integer(w[1]) : std::nullopt;
      if (!p.keys.empty() || p.frames || !n || *n < 1 || *n > 1000000)
        throw input_error_at_line(path, number, "expected \"frames N\" (1..1000000) before the keys");
      p.frames = int(*n);
      continue;
    }
    if (w.size() != 10 && w.size() != 11) {
      throw input_error_at_line(path, number,
                                "expected time, eye x y z, center x y z, up x y z and an optional zoom: 10 or 11 "
                                "numbers, found " +
                                    std::to_string(w.size()) + " words");
    }
    std::vector<double> v;
    for (const std::string& s : w) {
      const auto x = parse_finite_real(s);
      if (!x) throw input_error_at_line(path, number, "expected a number, found '" + s + "'");
      v.push_back(*x);
    }
    CameraKey k{v[0], {{v[1], v[2], v[3]}, {v[4], v[5], v[6]}, {v[7], v[8], v[9]}}, w.size() == 11 ? v[10] : 1.0};
    if (!p.keys.empty() && !(k.time > p.keys.back().time))
      throw input_error_at_line(path, number,
                                "key time " + w[0] + " does not follow the one before: times must increase");
    if (!(glm::length(k.view.eye - k.view.center) > 0))
      throw input_error_at_line(path, number,
                                "the eye is at the center: a view needs the eye away from what it looks at");
    if (!(glm::length(glm::cross(k.view.up, k.view.eye - k.view.center)) >
          1e-12 * glm::length(k.view.eye - k.view.center) * glm::length(k.view.up)))
      throw input_error_at_line(path, number, "up is zero or along the view direction");
    if (!(k.zoom >= kMinZoom && k.zoom <= kMaxZoom))
      throw input_error_at_line(path, number, "zoom must be from 1e-09 to 1e+09, found " + w[10]);
    p.keys.push_back(k);
  }
  if (p.keys.empty()) throw input_error(path, "the camera path has no key (time, eye, center, up[, zoom] a line)");
  return p;
}

ViewTranslation parse_translation(const std::string& offset, const std::string& frames) {
  const auto d = parse_vector3(offset);
  if (!d) throw InputError("--translate: expected DX,DY,DZ, found '" + offset + "'");
  const auto n = parse_integer(frames);
  if (!n || *n < 1 || *n > 1000000)
    throw InputError("--translate: expected a frame count N in 1..1000000, found '" + frames + "'");
  return {*d, int(*n)};
}

}  // namespace pvr
