#pragma once
// An object inflated from a free outline (dissertation 5.3.1, after Teddy): wide areas fat,
// narrow ones thin. The flat region is triangulated once and both sheets (front z < 0, back
// z > 0) share it and the rim (z = 0). The height is distance-based: a round cross-section as
// wide as the widest disc that fits around the point, lightly smoothed (docs/approximate-3d.md,
// "Building an object"): a circle gives a sphere, a band of half-width w a round tube of
// radius w, so thickness follows the local width as Teddy's chordal axis makes it, without
// building the axis.
#include <cstddef>
#include <vector>

#include <glm/vec2.hpp>

#include "core/approx/approx_mesh.hpp"
#include "core/base/result.hpp"

namespace ink {

/// The inflated mesh of a checked outline (outlineOf), its height scaled by `depth`, about
/// `detail` triangles. Vertices, triangles and normals only.
Result<ApproxMesh> inflateOutline(const std::vector<glm::dvec2>& outline, double depth, std::size_t detail);

}  // namespace ink
