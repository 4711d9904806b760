#pragma once
// Camera animations besides a rotation (Figure 41's flights): a path of key
// frames (`--path FILE`), each a time, a look-at view and a zoom, interpolated
// between keys — the view's orientation spherically (a quaternion slerp of the
// frame the eye looks along), the point looked at and the eye's distance from
// it linearly, the zoom geometrically — and a translation of the view
// (`--translate DX,DY,DZ N`).
#include <string>
#include <vector>

#include "pvr/core/camera.hpp"

namespace pvr {

struct CameraKey {
  double time = 0;
  LookAt view;
  double zoom = 1;
};

struct CameraPath {
  std::vector<CameraKey> keys;  // times increasing
  int frames = 0;               // a static dataset's frames, evenly spaced over the keys' times (0: one a key)

  bool empty() const { return keys.empty(); }
  // The view at `time`: a key's own at its time, interpolated between keys,
  // the end keys' before the first and after the last.
  CameraKey at(double time) const;
  // A static dataset's frame f of n: its time, evenly spaced from the first key to the last.
  double frame_time(int f, int n) const;
};

// The text format, one key a line ('#' starts a comment), an optional first
// line "frames N":
//   time  eye_x eye_y eye_z  center_x center_y center_z  up_x up_y up_z  [zoom]
// Throws InputError naming the file and line: a malformed line, times that do
// not increase, the eye at the center, up along the view, fewer than one key.
CameraPath read_camera_path(const std::string& path);

// A translation of the view: frame i of n moved by i/(n-1) of `offset` (the
// first frame where it was, the last moved by all of it); `frames` is the N
// the option gave.
struct ViewTranslation {
  glm::dvec3 offset{0};
  int frames = 1;
  bool empty() const { return offset == glm::dvec3(0); }
  glm::dvec3 at(int frame, int n) const { return n > 1 ? offset * (double(frame) / double(n - 1)) : glm::dvec3(0); }
};

// "DX,DY,DZ" and "N"; throws InputError naming --translate.
ViewTranslation parse_translation(const std::string& offset, const std::string& frames);

}  // namespace pvr
