#pragma once
// The objects of a model as one extreme shows them: each object's mesh (built from its source,
// derived, never saved) under the extreme's pose, or at rest where the extreme has none. What
// the commands paint on and copy silhouettes from, and the studio draws guide lines of.
#include <string>
#include <vector>

#include "core/approx/approx_mesh.hpp"
#include "core/approx/surface_ray.hpp"

namespace ink {

/// One mesh per object, in order; an object whose source does not build gets an empty mesh
/// (no triangles: nothing is hit, nothing outlined) and its problem in `problems`.
struct ObjectMeshes {
  std::vector<ApproxMesh> meshes;
  std::vector<std::string> problems;  // per object, "" when built
};
ObjectMeshes buildObjectMeshes(const ApproxSpec& spec);

/// The identity pose of `spec`'s objects for `extremeId` (an extreme without a pose of its own).
ApproxPose restPose(const ApproxSpec& spec, const std::string& extremeId);
/// The pose `extremeId` shows: its own, or the rest pose.
ApproxPose poseShown(const ApproxSpec& spec, const std::string& extremeId);

/// Every object placed as extreme `extremeId` shows it, index for index with spec.objects
/// (`meshes` must outlive the result).
std::vector<PosedObject> posedObjects(const ApproxSpec& spec, const std::vector<ApproxMesh>& meshes,
                                      const std::string& extremeId);

}  // namespace ink
