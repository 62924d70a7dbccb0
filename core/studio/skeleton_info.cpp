#include "core/studio/skeleton_info.hpp"

namespace ink {

SkeletonInfo infoOf(const Skeleton& s) {
  SkeletonInfo info;
  for (const Bone& b : s.bones)
    info.bones.push_back({b.id, b.name, b.parentId, b.length, {b.head.x, b.head.y, b.head.z},
                          anglesFromRotation(b.rest), b.limits});
  for (const BoneBinding& b : s.bindings) {
    BindingInfo& x = info.bindings.emplace_back(BindingInfo{b.partId, b.curveId, b.boneId, b.secondBoneId, {}});
    for (const WeightKnot& k : b.weights) x.weights.push_back({k.at, k.first, k.second});
  }
  info.overrides = s.overrides;
  return info;
}

}  // namespace ink
