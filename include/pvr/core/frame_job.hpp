#pragma once
// What every render job shares, whatever it renders: the data and transfer
// function to read, the image size, the view and rotation, and where the frames
// and their statistics go. The volume and mesh jobs add their casters' knobs;
// the MPI pipeline needs no more than this to drive any of them.
#include <string>

#include "pvr/core/camera.hpp"
#include "pvr/core/camera_path.hpp"
#include "pvr/core/knob_table.hpp"
#include "pvr/core/rotation.hpp"
#include "pvr/core/time_selection.hpp"

namespace pvr {

struct FrameJob {
  std::string dataset;  // file or generator spec (gen:blobs:SIZE)
  std::string array;    // VTK XML files: the point-data array to render (empty: the active scalars)
  TimeSelection time;   // a time series' steps to render (--time, --time-values); all by default
  std::string tf;       // transfer-function file, or an inline list "{s r g b o} ..."
  std::string out_pattern;
  std::string stats_path;  // optional JSON
  int width = 512, height = 512;
  Rotation rotation;
  CameraSpec camera;          // projection, fov and look-at; the rotation fills axis/angle per frame
  CameraPath path;            // --path: key frames whose views replace the rotation's
  ViewTranslation translate;  // --translate: the view moved over the frames
  bool quiet = false;         // no progress line, no summary
  // The number the first frame's file gets (the pipeline renders a series a
  // step at a time: step f's one frame is frame f of the series).
  int first_frame = 0;
};

// The knobs every job has, in their wire order: dataset (the command line's
// positional argument), array, time (which carries time-values too), tf, out, size (-imagesz in sessions), rotate,
// perspective, zoom, eye, center, up; stats and quiet on the command line only;
// first-frame on the wire only.
// A look-at view travels with eye (center and up with it).
const KnobTable<FrameJob>& frame_knobs();

// Settles the job's frame count into rotation.frames: a series' steps
// (`series_steps` > 0), else the largest N of --rotate, --path and
// --translate; every N given must be 1 or that count. Throws InputError when
// they disagree, or a path is given with a rotation range or a look-at view.
void settle_frames(FrameJob& job, int series_steps);

// Frame f's view (after settle_frames): the rotation's angle, the path's key
// view and zoom at `time` (NaN: the frame's own time along the path), the
// translation's share.
CameraSpec frame_view(const FrameJob& job, int frame, double time);

}  // namespace pvr
