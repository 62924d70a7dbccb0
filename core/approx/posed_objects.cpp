#include "core/approx/posed_objects.hpp"

#include "core/approx/object_pose.hpp"

namespace ink {

ObjectMeshes buildObjectMeshes(const ApproxSpec& spec) {
  ObjectMeshes out;
  out.meshes.resize(spec.objects.size());
  out.problems.resize(spec.objects.size());
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    Result<ApproxMesh> m = buildApproxObject(spec.objects[i]);
    if (m) out.meshes[i] = std::move(m).value();
    else out.problems[i] = m.error();
  }
  return out;
}

ApproxPose restPose(const ApproxSpec& spec, const std::string& extremeId) {
  ApproxPose p;
  p.extremeId = extremeId;
  p.objects.resize(spec.objects.size());
  return p;
}

ApproxPose poseShown(const ApproxSpec& spec, const std::string& extremeId) {
  if (const ApproxPose* p = spec.poseOf(extremeId); p && p->objects.size() == spec.objects.size()) return *p;
  return restPose(spec, extremeId);
}

std::vector<PosedObject> posedObjects(const ApproxSpec& spec, const std::vector<ApproxMesh>& meshes,
                                      const std::string& extremeId) {
  const ApproxPose pose = poseShown(spec, extremeId);
  std::vector<PosedObject> out;
  out.reserve(spec.objects.size());
  for (std::size_t i = 0; i < spec.objects.size() && i < meshes.size(); ++i)
    out.push_back({&meshes[i], objectToView(pose, i, glm::dvec3(meshes[i].centre), spec.pivot)});
  return out;
}

}  // namespace ink
