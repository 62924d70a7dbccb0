#pragma once
// An object's surface at rest seen straight on from the front and from the back: where the
// line through a point (x, y) of the drawing plane meets the front sheet (nearest the viewer)
// or the back sheet (farthest). Re-projecting paint onto a redrawn object keeps each particle's
// x, y and sheet (paint_particles.hpp); castRay only answers for the front.
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/approx/approx_mesh.hpp"

namespace ink {

struct SheetHit {
  glm::dvec3 position{0, 0, 0};
  glm::dvec3 normal{0, 0, -1};  // interpolated from the vertex normals, unit
};

class SurfaceSheets {
 public:
  /// Bins the mesh's triangles (as seen along z) in a uniform grid of about one triangle a cell.
  explicit SurfaceSheets(const ApproxMesh& mesh);
  /// The front (`back` false) or back sheet's point at `at`, or none outside the outline.
  std::optional<SheetHit> at(glm::dvec2 at, bool back) const;

 private:
  const ApproxMesh& mesh_;
  glm::dvec2 lo_{0, 0};
  double cell_ = 1;
  std::size_t columns_ = 0, rows_ = 0;
  std::vector<std::uint32_t> first_;     // per cell (+1): where its triangles start in `triangles_`
  std::vector<std::uint32_t> triangles_;
};

}  // namespace ink
