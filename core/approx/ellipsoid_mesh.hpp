#pragma once
// The ellipsoid an ellipse becomes (dissertation 5.3.1: "drawing an ellipse generates an
// elliptical 3D object"): the fitted ellipse's semi-axes in the drawing plane, `depth` along
// the view axis. Meshed in rings of latitude about the view axis (poles at the front and the
// back), so that the rim (z = 0) is one ring and every direction is sampled alike.
#include <cstddef>

#include "core/approx/approx_mesh.hpp"

namespace ink {

/// About `detail` triangles; vertices exactly on the surface, normals the surface's.
ApproxMesh ellipsoidMesh(const EllipseFit& ellipse, double depth, std::size_t detail);

}  // namespace ink
