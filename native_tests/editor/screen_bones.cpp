#include "native_tests/editor/screen_bones.hpp"

#include <gtest/gtest.h>

#include "core/anim/scene_at_frame.hpp"

namespace ink::test {

std::vector<ScreenBone> screenBonesAt(const Document& doc, double frame) {
  const Scene s = sceneAtFrame(doc.scene, doc.timeline, frame);
  RiggedModel rig;
  rig.build(doc.models.at(0), doc.models.at(0).skeleton);
  return rig.screenBones(s.instances.at(0), s.camera);
}

ScreenBone screenBoneAt(const Document& doc, const std::string& boneId, double frame) {
  for (const ScreenBone& b : screenBonesAt(doc, frame))
    if (b.boneId == boneId) return b;
  ADD_FAILURE() << "no screen bone " << boneId;
  return {};
}

}  // namespace ink::test
