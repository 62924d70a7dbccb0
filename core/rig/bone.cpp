#include "core/rig/bone.hpp"

namespace ink {

std::size_t Skeleton::boneIndex(std::string_view id) const {
  for (std::size_t i = 0; i < bones.size(); ++i)
    if (bones[i].id == id) return i;
  return kNoBone;
}

}  // namespace ink
