#pragma once
// `pvr render`: a dataset, a transfer function, a view or rotation
// animation, and where the frames go. The program's main only parses
// arguments into a RenderJob and calls run_render_job().
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pvr/core/camera.hpp"
#include "pvr/core/image.hpp"
#include "pvr/core/transfer_function.hpp"
#include "pvr/core/volume.hpp"
#include "pvr/regular/render_settings.hpp"

namespace pvr {

// "X,Y,Z" and "S,E:N": N frames at S + i (E - S) / N degrees, i = 0..N-1, so
// "0,360:72" is a full turn in 5-degree steps without repeating 0.
struct Rotation {
  glm::dvec3 axis{0, 1, 0};
  double start_degrees = 0, end_degrees = 0;
  int frames = 1;
  std::vector<double> angles() const;
};
Rotation parse_rotation(const std::string& axis, const std::string& range);

// printf-style frame pattern with at most one integer conversion (%d, %03d, %i);
// "%%" is a literal percent. Throws InputError for anything else.
std::string format_frame_path(const std::string& pattern, int frame);
void validate_frame_pattern(const std::string& pattern, int frames);

// A transfer-function file, or an inline list "{s r g b o} ..." (any '{' makes it a list).
TransferFunction load_transfer_function(const std::string& spec);

struct RenderJob {
  std::string dataset;     // file or gen:blobs:SIZE
  std::string tf;          // transfer-function file, or an inline list "{s r g b o} ..."
  std::string out_pattern;
  std::string stats_path;  // optional JSON
  int width = 512, height = 512;
  Rotation rotation;
  CameraSpec camera;       // projection, fov and look-at; the rotation fills axis/angle per frame
  RenderSettings settings;
  bool quiet = false;      // no progress line, no summary
  // When set, each finished frame goes here instead of to a file (pvr serve),
  // and out_pattern is not used.
  std::function<void(int frame, const Image& image)> on_frame;
  // The dataset already read (pvr serve keeps it between renders); null: read it.
  std::shared_ptr<const Volume> volume;
};

// Renders every frame and writes images (and stats). Returns the number of frames.
int run_render_job(const RenderJob& job);

}  // namespace pvr
