#include "pvr/irregular/sweep/mesh_camera.hpp"

#include <string>

#include "pvr/core/error.hpp"

namespace pvr {
namespace {

double framing_radius(const TetMesh& mesh) {
  const double r = 0.5 * glm::length(mesh.hi - mesh.lo);
  return r > 0.0 ? r : 1.0;  // an empty mesh or a single point still gets a view
}

CameraSpec relative_to(CameraSpec spec, glm::dvec3 centre) {
  if (spec.look_at) {
    spec.look_at->eye -= centre;
    spec.look_at->center -= centre;
  }
  return spec;
}

}  // namespace

MeshCamera::MeshCamera(const TetMesh& mesh, const CameraSpec& spec, int width, int height)
    : centre_(0.5 * (mesh.lo + mesh.hi)), camera_(relative_to(spec, centre_), framing_radius(mesh), width, height) {}

bool MeshCamera::mesh_in_front(const TetMesh& mesh) const {
  if (!perspective()) return true;
  const double near = 1e-9 * glm::length(mesh.hi - mesh.lo);
  std::size_t behind = 0;
  for (const glm::dvec3& p : mesh.positions) behind += camera_depth(p) <= near;
  if (behind == 0) return true;
  if (behind == mesh.positions.size()) return false;
  throw InputError("perspective view: " + std::to_string(behind) + " of " + std::to_string(mesh.positions.size()) +
                   " vertices are at or behind the eye plane; move the eye out of the mesh (--eye, --zoom) or render "
                   "orthographically");
}

}  // namespace pvr
