#pragma once
// From a point on the paper to the surface of the objects under it (dissertation 5.3.3:
// "transform screen position to 3D object space"): an orthographic ray along the view axis.
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/approx/approx_mesh.hpp"
#include "core/approx/object_pose.hpp"

namespace ink {

/// An object as one extreme shows it.
struct PosedObject {
  const ApproxMesh* mesh = nullptr;
  ObjectToView place;
};

struct SurfaceHit {
  std::uint32_t object = 0;      // index into the posed objects
  double depth = 0;              // view z of the hit (smaller is nearer the viewer)
  glm::dvec3 position{0, 0, 0};  // object space
  glm::dvec3 normal{0, 0, -1};   // object space, unit, outward (interpolated)
};

/// The nearest front hit of the view ray through `point` (model px) on any of `objects`, or
/// none. `only`: look at that object alone (painting on a chosen primitive's object).
std::optional<SurfaceHit> castRay(const std::vector<PosedObject>& objects, glm::dvec2 point,
                                  std::optional<std::uint32_t> only = std::nullopt);

/// A point that misses every object (paint leaving the outline on purpose: a furry edge) is
/// tied to the nearest point of the object's outline as seen (its rim): the rim's surface point
/// and normal, and the miss's offset from it turned into object space, so the particle follows
/// the object in every extreme. None when no object is given.
std::optional<SurfaceHit> nearestRim(const std::vector<PosedObject>& objects, glm::dvec2 point,
                                     std::optional<std::uint32_t> only = std::nullopt);

}  // namespace ink
