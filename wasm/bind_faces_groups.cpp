// Faces: emotion groups (core/studio/studio_faces_groups.cpp, docs/faces.md "Emotion groups").
#include "wasm/bind.hpp"

namespace ink {

using js::toJs;

void bindFacesGroups(StudioClass& c) {
  c.function("emotionGroups", +[](const Page& p, std::string model) { return toJs(p.studio.emotionGroups(model)); })
      .function("newEmotionGroup", +[](Page& p, std::string instance, std::string name) {
        return toJs(p.studio.newEmotionGroup(instance, name));
      })
      .function("renameEmotionGroup", +[](Page& p, std::string model, std::string group, std::string name) {
        return toJs(p.studio.renameEmotionGroup(model, group, name));
      })
      .function("deleteEmotionGroup", +[](Page& p, std::string model, std::string group) {
        return toJs(p.studio.deleteEmotionGroup(model, group));
      })
      .function("applyEmotionGroup", +[](Page& p, std::string instance, std::string group, double amount) {
        return toJs(p.studio.applyEmotionGroup(instance, group, amount));
      });
}

}  // namespace ink
