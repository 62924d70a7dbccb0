#include "core/commands/model_edits.hpp"

#include <algorithm>

#include "core/anim/track_property.hpp"
#include "core/commands/channel_ops.hpp"
#include "core/commands/gas_edits.hpp"
#include "core/commands/tree_edits.hpp"

namespace ink {

EditPlan fromSteps(const Document& doc, StepsPlan steps, std::string label) {
  if (!steps) return steps.refusal();
  return PlannedEdit{modelEdit(doc, std::move(steps).value(), std::move(label)), {}};
}

EditPlan planCreateModel(const Document& doc, std::string name, const std::vector<std::size_t>& fromSketch) {
  if (name.empty()) return refuse("a model needs a name");
  Document ids = doc;  // only nextId is used; ids are minted in order: model, then extreme
  ids.strokes.clear(), ids.models.clear();
  std::string modelId = ids.newId('m');
  DocumentModel m = makeDocumentModel(modelId, std::move(name));
  Extreme first;
  first.id = ids.newId('e');
  first.coords = m.defaultCoords();
  PlannedEdit p;
  p.id = modelId;
  p.edit.label = "New model";
  p.edit.nextIdBefore = doc.nextId;
  p.edit.nextIdAfter = ids.nextId;
  for (std::size_t i : fromSketch) {
    if (i >= doc.strokes.size()) return refuse("no stroke at index " + std::to_string(i));
    first.curves.push_back(doc.strokes[i]);
    p.edit.removed.push_back({i, doc.strokes[i]});
  }
  m.extremes.push_back(std::move(first));
  p.edit.modelSteps.push_back(step::InsertModel{doc.models.size(), std::move(m)});
  return p;
}

EditPlan planDeleteModel(const Document& doc, const std::string& modelId) {
  auto i = modelIndex(doc.models, modelId);
  if (!i) return refuse("no model " + modelId);
  PlannedEdit p;
  p.edit = modelEdit(doc, {step::RemoveModel{*i, doc.models[*i]}}, "Delete model");
  keepTreeAssignments(doc, p);  // a repository element gone: the trees draw with the others
  keepGasReferences(doc, p);    // a component gone: the phenomena draw with the others
  Scene scene = doc.scene;
  std::vector<std::string> gone;
  for (const Instance& in : scene.instances)
    if (in.modelId == modelId) gone.push_back(in.id);
  if (!gone.empty()) {
    std::erase_if(scene.instances, [&](const Instance& in) { return in.modelId == modelId; });
    Timeline tl = doc.timeline;
    std::erase_if(tl.tracks, [&](const Track& t) {
      return std::find(gone.begin(), gone.end(), t.target.object) != gone.end();
    });
    p.edit.sceneBefore = doc.scene, p.edit.sceneAfter = std::move(scene);
    if (!(tl == doc.timeline)) p.edit.timelineBefore = doc.timeline, p.edit.timelineAfter = std::move(tl);
  }
  return p;
}

EditPlan planRemoveChannelEverywhere(const Document& doc, const std::string& modelId, const std::string& channelId) {
  auto i = modelIndex(doc.models, modelId);
  if (!i) return refuse("no model " + modelId);
  EditPlan p = fromSteps(doc, planRemoveChannel(doc.models[*i], channelId), "Remove channel");
  if (!p) return p;
  dropFromInstances(
      doc, modelId, p.value(),
      [&](Instance& in) { eraseInstanceValue(in, channelProperty(channelId)); },
      [&](const std::string& property) { return property == channelProperty(channelId); });
  return p;
}

void dropFromInstances(const Document& doc, const std::string& modelId, PlannedEdit& p,
                       const std::function<void(Instance&)>& drop,
                       const std::function<bool(const std::string& property)>& animates) {
  Scene scene = doc.scene;
  std::vector<std::string> instances;
  for (Instance& in : scene.instances) {
    if (in.modelId != modelId) continue;
    instances.push_back(in.id);
    drop(in);
  }
  Timeline tl = doc.timeline;
  std::erase_if(tl.tracks, [&](const Track& t) {
    return animates(t.target.property) &&
           std::find(instances.begin(), instances.end(), t.target.object) != instances.end();
  });
  if (!(scene == doc.scene)) p.edit.sceneBefore = doc.scene, p.edit.sceneAfter = std::move(scene);
  if (!(tl == doc.timeline)) p.edit.timelineBefore = doc.timeline, p.edit.timelineAfter = std::move(tl);
}

}  // namespace ink
