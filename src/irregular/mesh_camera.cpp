#include "pvr/irregular/mesh_camera.hpp"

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

}  // namespace pvr
