#pragma once
// How the camera sees each branch of a placed tree, once per frame (dissertation 8.4.1-8.4.2):
// where its base and tip are in the picture, its average depth (the drawing order), and the
// yaw and pitch its drawing is in-betweened at, from the branch's own orientation in the world.
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/anim/scene.hpp"
#include "core/anim/view_angles.hpp"
#include "core/geom/vec2.hpp"
#include "core/tree/branch.hpp"

namespace ink {

/// Where a tree stands in the scene: a tree point p lands at position + scale * orientation * p.
struct TreePlacement {
  glm::dvec3 position{0.0};
  glm::dmat3 orientation{1.0};
  double scale = 1;
  bool operator==(const TreePlacement&) const = default;
};

struct BranchInView {
  Vec2 base{0, 0}, tip{0, 0};  // picture positions, scene px (the optical axis at 0, 0)
  double depth = 0;            // the average of base's and tip's depths along the view axis
  double scale = 0;            // picture px per tree px at the branch's middle (f / depth * placement scale)
  ViewAngles angles;           // the branch's drawing seen from the camera
  bool inFront = false;        // both ends in front of the camera
};

/// The frame of a branch's drawing (drawn upright, as the animator draws branches): its up (-y)
/// along the branch's heading H, its right (+x) along -L, its +z along -U; the identity for a
/// branch straight up at rest.
glm::dmat3 branchDrawingFrame(const Branch& b);

/// Every branch of `tree` placed by `placement` and seen by `camera`, into `out` (one per branch).
void seeBranches(const TreeSkeleton& tree, const TreePlacement& placement, const Camera& camera,
                 std::vector<BranchInView>& out);

}  // namespace ink
