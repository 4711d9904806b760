#pragma once
// `pvr render MESH`: a tetrahedral mesh (or a PLOT3D grid made into one), a
// transfer function, a view or rotation, and where the frames go — the
// regular-grid job's flags plus the mesh casters' knobs.
#include <functional>
#include <memory>
#include <string>

#include "pvr/core/frame_job.hpp"
#include "pvr/core/image.hpp"
#include "pvr/core/transfer_function.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "pvr/irregular/mesh/mesh_source.hpp"
#include "pvr/irregular/mesh/tet_mesh.hpp"
#include "pvr/irregular/sweep/mesh_render_settings.hpp"

namespace pvr {

// A mesh's job: the shared part (its dataset: .tet, .node/.ele, .vtk unstructured,
// or a PLOT3D XYZ file with source.q_file) plus the mesh casters' knobs.
struct MeshRenderJob : FrameJob {
  MeshSource source;  // a PLOT3D grid's Q file, quantity and stride
  MeshRenderSettings settings;
  // pvr serve: each finished frame goes here instead of its file; the mesh already read (or null).
  std::function<void(int frame, const Image& image)> on_frame;
  std::shared_ptr<const TetMesh> mesh;
};

// Renders every frame, writes the images, the stats and the scanline CSV.
// Returns the number of frames. Throws InputError for bad input.
int run_mesh_render_job(const MeshRenderJob& job);

}  // namespace pvr
