// The studio's emotion groups (dissertation 6.3.1, docs/faces.md "Emotion groups"): listed per
// model, made from an instance's emotion values at the playhead, renamed, deleted, and applied
// to an instance at the playhead with an amount. core/commands plans each edit; the editor
// commits it as one undo step.
#include "core/commands/emotion_group_edits.hpp"
#include "core/studio/studio.hpp"

namespace ink {

namespace {

/// The instance a call names: `instanceId`, or the timeline's when it is "".
std::string instanceOrTimeline(const std::string& instanceId, const std::string& timelines) {
  return instanceId.empty() ? timelines : instanceId;
}

}  // namespace

Result<std::vector<EmotionGroup>> Studio::emotionGroups(const std::string& modelId) const {
  const DocumentModel* m = model(modelId);
  if (!m) return refuse("no model " + modelId);
  return m->emotionGroups;
}

Result<std::string> Studio::newEmotionGroup(const std::string& instanceId, const std::string& name) {
  const std::string id = instanceOrTimeline(instanceId, timelineInstance());
  if (id.empty()) return refuse("the scene has no instance to read an expression from: add one (Timeline)");
  return done(editor_.commitEdit(planNewEmotionGroup(document(), id, currentFrame(), name)));
}

Result<> Studio::renameEmotionGroup(const std::string& modelId, const std::string& groupId, const std::string& name) {
  return done(editor_.commitEdit(planRenameEmotionGroup(document(), modelId, groupId, name)).withoutValue());
}

Result<> Studio::deleteEmotionGroup(const std::string& modelId, const std::string& groupId) {
  return done(editor_.commitEdit(planDeleteEmotionGroup(document(), modelId, groupId)).withoutValue());
}

Result<> Studio::applyEmotionGroup(const std::string& instanceId, const std::string& groupId, double amountPercent) {
  const std::string id = instanceOrTimeline(instanceId, timelineInstance());
  if (id.empty()) return refuse("the scene has no instance to key an expression on: add one (Timeline)");
  Result<> r =
      done(editor_.commitEdit(planApplyEmotionGroup(document(), id, groupId, currentFrame(), amountPercent)).withoutValue());
  // The keys change the camera's picture: show it, as turning a group does.
  if (r) setCameraView(true);
  return r;
}

}  // namespace ink
