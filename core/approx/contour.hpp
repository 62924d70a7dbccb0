#pragma once
// Where an object's surface turns from facing the viewer to facing away, in one view: the
// zero crossings of the view normal's z (vertex normals, interpolated along edges), chained
// across neighbouring triangles into loops. Smooth where a mesh's edge contour would zig-zag,
// and, on a closed mesh, always closed loops.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "core/approx/approx_mesh.hpp"
#include "core/approx/object_pose.hpp"

namespace ink {

struct ContourPoint {
  glm::dvec3 object{0};                   // object space
  glm::dvec3 view{0};                     // view space
  glm::dvec3 normal{0, 0, -1};            // object space, unit
  std::uint32_t triangle = kNoNeighbour;  // a triangle the point's edge belongs to
};

struct ContourLoop {
  std::vector<ContourPoint> points;
  bool closed = false;  // the last point joins the first
};

std::vector<ContourLoop> contourLoops(const ApproxMesh& mesh, const ObjectToView& place);

}  // namespace ink
