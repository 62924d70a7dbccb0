// The editor's facial emotion channels: each one undo step (core/commands/emotion_channel_ops).
#include "core/commands/emotion_channel_ops.hpp"
#include "core/editor/editor_state.hpp"
#include "core/editor/model_lookup.hpp"

namespace ink {

Result<std::string> Editor::addEmotionChannel(const std::string& modelId, std::string name,
                                              std::vector<std::string> partIds) {
  Document& doc = s_->ctx.doc;
  const DocumentModel* m = modelById(doc, modelId);
  if (!m) return noModel(modelId);
  Document ids;
  ids.nextId = doc.nextId;
  const std::string id = ids.newId('c');
  EditPlan p = fromSteps(doc, planAddEmotionChannel(*m, id, std::move(name), std::move(partIds)), "Add emotion channel");
  if (!p) return p.refusal();
  p.value().edit.nextIdAfter = ids.nextId;
  p.value().id = id;
  return s_->commitPlan(std::move(p));
}

Result<> Editor::setEmotionChannelParts(const std::string& modelId, const std::string& channelId,
                                        std::vector<std::string> partIds) {
  const DocumentModel* m = modelById(s_->ctx.doc, modelId);
  if (!m) return noModel(modelId);
  return s_->commitPlan(fromSteps(s_->ctx.doc, planSetEmotionParts(*m, channelId, std::move(partIds)), "Emotion parts"))
      .withoutValue();
}

}  // namespace ink
