#include "core/tree/tree_view.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "core/anim/projection.hpp"
#include "core/anim/rotation.hpp"

namespace ink {

glm::dmat3 branchDrawingFrame(const Branch& b) { return glm::dmat3(-b.world[1], -b.world[0], -b.world[2]); }

void seeBranches(const TreeSkeleton& tree, const TreePlacement& placement, const Camera& camera,
                 std::vector<BranchInView>& out) {
  const CameraView view = cameraView(camera);
  const glm::dmat3 turn = placement.orientation;
  const glm::dmat3 cameraRotation = rotationOf(camera.orientation);  // once, not per branch
  out.resize(tree.branches.size());
  for (std::size_t i = 0; i < tree.branches.size(); ++i) {
    const Branch& b = tree.branches[i];
    const glm::dvec3 base = placement.position + placement.scale * (turn * b.base);
    const glm::dvec3 tip = placement.position + placement.scale * (turn * b.tip);
    const ProjectedPoint pb = project(view, base), pt = project(view, tip);
    BranchInView& v = out[i];
    v.base = pb.picture;
    v.tip = pt.picture;
    v.depth = 0.5 * (pb.depth + pt.depth);
    v.inFront = pb.inFront && pt.inFront;
    v.scale = v.inFront ? view.focalLength / v.depth * placement.scale : 0;
    v.angles = viewAnglesOf(turn * branchDrawingFrame(b), 0.5 * (base + tip), camera, cameraRotation);
  }
}

}  // namespace ink
