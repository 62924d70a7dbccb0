#include "core/commands/emotion_group_edits.hpp"

#include <cmath>

#include "core/anim/track_edit.hpp"
#include "core/anim/track_property.hpp"
#include "core/base/number_text.hpp"
#include "core/commands/scene_edits.hpp"
#include "core/doc/name_limit.hpp"
#include "core/face/emotion_groups.hpp"

namespace ink {

namespace {

const Instance* findInstanceIn(const Scene& scene, const std::string& id) {
  for (const Instance& in : scene.instances)
    if (in.id == id) return &in;
  return nullptr;
}

/// The instance and its model, or why not.
Result<std::pair<const Instance*, const DocumentModel*>> instanceAndModel(const Document& doc,
                                                                          const std::string& instanceId) {
  const Instance* in = findInstanceIn(doc.scene, instanceId);
  if (!in) return refuse("no instance " + instanceId);
  auto m = modelIndex(doc.models, in->modelId);
  if (!m) return refuse("instance " + instanceId + " has no model");
  return std::pair{in, &doc.models[*m]};
}

Result<> checkFrame(double frame) {
  if (!std::isfinite(frame) || frame < 0) return refuse("a key needs a frame >= 0");
  return {};
}

/// The model's groups changed by `change` as one step of its header.
template <class Change>
EditPlan headerEdit(const Document& doc, const DocumentModel& m, const char* label, Change change) {
  ModelHeader before = headerOf(m), after = before;
  change(after.emotionGroups);
  return fromSteps(doc, ModelSteps{step::SetHeader{m.id, std::move(before), std::move(after)}}, label);
}

std::optional<std::size_t> groupIndex(const DocumentModel& m, const std::string& groupId) {
  for (std::size_t i = 0; i < m.emotionGroups.size(); ++i)
    if (m.emotionGroups[i].id == groupId) return i;
  return std::nullopt;
}

}  // namespace

std::vector<double> emotionValuesAt(const Document& doc, const Instance& instance, const DocumentModel& model,
                                    double frame) {
  std::vector<double> out(model.channels.size(), 0.0);
  for (std::size_t i = 0; i < model.channels.size(); ++i) {
    const Channel& c = model.channels[i];
    if (!c.emotion()) continue;
    const TrackProperty property{PropertyKind::Channel, c.id};
    if (const Track* t = doc.timeline.find(TrackTarget{instance.id, trackPropertyName(property)}); t && t->animates())
      out[i] = t->valueAt(frame);
    else
      out[i] = readProperty(instance, property, &model).value_or(c.defaultValue);
  }
  return out;
}

EditPlan planNewEmotionGroup(const Document& doc, const std::string& instanceId, double frame, std::string name) {
  auto found = instanceAndModel(doc, instanceId);
  if (!found) return found.refusal();
  if (Result<> f = checkFrame(frame); !f) return f.refusal();
  const auto [in, m] = found.value();
  EmotionGroup g;
  g.name = std::move(name);
  g.members = degreesFromValues(*m, emotionValuesAt(doc, *in, *m, frame));
  if (g.members.empty()) {
    bool any = false;
    for (const Channel& c : m->channels) any = any || c.emotion();
    if (!any) return refuse("model " + m->name + " has no emotion channels: add one to a part first");
    return refuse("no emotion channel of " + instanceId + " is above 0 % at frame " + numberText(frame) +
                  ": set the expression first");
  }
  Document ids;
  ids.nextId = doc.nextId;
  g.id = ids.newId('g');
  if (std::string why = emotionGroupProblem(*m, g, kMaxNameBytes); !why.empty()) return refuse(why);
  std::string id = g.id;
  EditPlan p = headerEdit(doc, *m, "New emotion group", [&](std::vector<EmotionGroup>& gs) { gs.push_back(g); });
  if (!p) return p;
  p.value().edit.nextIdAfter = ids.nextId;
  p.value().id = std::move(id);
  return p;
}

EditPlan planRenameEmotionGroup(const Document& doc, const std::string& modelId, const std::string& groupId,
                                std::string name) {
  auto mi = modelIndex(doc.models, modelId);
  if (!mi) return refuse("no model " + modelId);
  const DocumentModel& m = doc.models[*mi];
  auto gi = groupIndex(m, groupId);
  if (!gi) return refuse("no emotion group " + groupId + " in model " + m.name);
  EmotionGroup g = m.emotionGroups[*gi];
  g.name = std::move(name);
  if (std::string why = emotionGroupProblem(m, g, kMaxNameBytes); !why.empty()) return refuse(why);
  return headerEdit(doc, m, "Rename emotion group", [&](std::vector<EmotionGroup>& gs) { gs[*gi] = std::move(g); });
}

EditPlan planDeleteEmotionGroup(const Document& doc, const std::string& modelId, const std::string& groupId) {
  auto mi = modelIndex(doc.models, modelId);
  if (!mi) return refuse("no model " + modelId);
  const DocumentModel& m = doc.models[*mi];
  auto gi = groupIndex(m, groupId);
  if (!gi) return refuse("no emotion group " + groupId + " in model " + m.name);
  return headerEdit(doc, m, "Delete emotion group",
                    [&](std::vector<EmotionGroup>& gs) { gs.erase(gs.begin() + std::ptrdiff_t(*gi)); });
}

EditPlan planApplyEmotionGroup(const Document& doc, const std::string& instanceId, const std::string& groupId,
                               double frame, double amountPercent) {
  auto found = instanceAndModel(doc, instanceId);
  if (!found) return found.refusal();
  if (Result<> f = checkFrame(frame); !f) return f.refusal();
  if (!std::isfinite(amountPercent) || amountPercent < 0 || amountPercent > 100)
    return refuse("the amount is 0 to 100 %");
  const DocumentModel& m = *found.value().second;
  const EmotionGroup* g = findEmotionGroup(m.emotionGroups, groupId);
  if (!g) return refuse("no emotion group " + groupId + " in model " + m.name);
  if (g->members.empty()) return refuse("emotion group " + g->name + " has no channels left to key");
  Timeline tl = doc.timeline;
  for (const EmotionDegree& d : scaledDegrees(*g, amountPercent)) {
    const TrackTarget target{instanceId, channelProperty(d.channelId)};
    Track* tr = nullptr;
    for (Track& t : tl.tracks)
      if (t.target == target) tr = &t;
    if (!tr) tl.tracks.push_back({target, {}}), tr = &tl.tracks.back();
    Key k;
    k.frame = frame;
    if (std::size_t at = keyIndexAt(*tr, frame); at < tr->keys.size()) k = tr->keys[at];
    k.value = d.degree;
    setKey(*tr, k);
  }
  return planTimeline(doc, std::move(tl), "Apply emotion group");
}

}  // namespace ink
