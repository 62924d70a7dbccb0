// The Editor's drawing target and its model, scene and timeline operations: each is planned
// (core/model/ops, core/doc/*_edits) and committed as one undoable edit.
#include "core/commands/model_edits.hpp"
#include "core/commands/scene_edits.hpp"
#include "core/editor/editor_state.hpp"
#include "core/editor/model_lookup.hpp"
#include "core/commands/channel_ops.hpp"
#include "core/commands/extreme_ops.hpp"
#include "core/commands/part_ops.hpp"
#include "core/commands/sorting_order.hpp"
#include "core/model/channel_values.hpp"

#include <utility>

namespace ink {

bool Editor::setTarget(const DrawingRef& ref) {
  if (!drawingOf(s_->ctx.doc, ref)) return false;
  s_->cancelGesture();
  s_->ctx.draft.reset();
  s_->ctx.target = ref;
  s_->ctx.setSelection({});
  return true;
}

namespace {
/// The model's in-between cache as the document is now (built again after any change).
const ExpressionCache& draftCache(EditContext& ctx, const DocumentModel& m) {
  if (ctx.draftCacheModel != m.id || ctx.draftCacheRevision != ctx.history.revision()) {
    ctx.draftCache.build(m);
    ctx.draftCacheModel = m.id;
    ctx.draftCacheRevision = ctx.history.revision();
  }
  return ctx.draftCache;
}
}  // namespace

Result<> Editor::targetInbetween(const std::string& modelId, std::vector<double> coords) {
  State& s = *s_;
  EditContext& ctx = s.ctx;
  if (ctx.draft && ctx.draft->inDocument) return {};  // a gesture is making it its extreme
  const DocumentModel* m = modelById(ctx.doc, modelId);
  if (!m) return noModel(modelId);
  if (std::string why = normaliseCoords(*m, coords); !why.empty()) return refuse(why);
  for (const Extreme& e : m->extremes)
    if (sameChannelCoords(m->channels, e.coords, coords)) {
      if (!(ctx.target == DrawingRef{modelId, e.id})) setTarget({modelId, e.id});
      return {};
    }
  if (ctx.onDraft() && ctx.draft->modelId == modelId && ctx.draft->coords == coords &&
      ctx.draft->revision == ctx.history.revision())
    return {};
  const std::uint64_t counter = ctx.doc.nextId;
  StepsPlan plan = planInbetweenExtreme(*m, "e" + std::to_string(counter), coords, draftCache(ctx, *m));
  if (!plan) {
    setTarget({});
    return plan.refusal();
  }
  InbetweenDraft d;
  d.modelId = modelId;
  d.coords = std::move(coords);
  d.revision = ctx.history.revision();
  d.idCounter = counter;
  d.insert = std::get<step::InsertExtreme>(std::move(plan.value().front()));
  const bool same = ctx.target == d.ref();
  if (!same) s.cancelGesture();
  ctx.draft = std::move(d);
  ctx.target = ctx.draft->ref();
  ctx.extentCache.clear();  // the same target with other curves
  ++s.inbetweenStamp;
  // The same curves at another place: what was selected or picked on it stays so.
  ctx.setSelection(same ? ctx.selection : std::vector<std::string>{});
  return {};
}

bool Editor::onInbetween() const { return s_->ctx.onDraft() && !s_->ctx.draft->inDocument; }
std::uint64_t Editor::inbetweenStamp() const { return s_->inbetweenStamp; }

std::string Editor::takeMadeExtreme() { return std::exchange(s_->ctx.madeExtreme, std::string()); }

const DrawingRef& Editor::target() const { return s_->ctx.target; }
const std::vector<Stroke>& Editor::targetCurves() const { return s_->ctx.drawing(); }

std::vector<std::string> Editor::hiddenCurves() const {
  std::vector<std::string> ids;
  for (const Stroke& s : s_->ctx.drawing())
    if (!s.visible) ids.push_back(s.id);
  return ids;
}

void Editor::setCurrentPart(std::string partId) { s_->ctx.currentPart = std::move(partId); }
const std::string& Editor::currentPart() const { return s_->ctx.currentPart; }

Result<std::string> Editor::createModel(std::string name, bool fromSelection) {
  State& s = *s_;
  s.cancelGesture();
  std::vector<std::size_t> picked;
  if (fromSelection && s.ctx.target.isSketch()) picked = s.ctx.selectedIndices();
  Result<std::string> r = s.commitPlan(planCreateModel(s.ctx.doc, std::move(name), picked));
  if (r.ok()) setTarget({r.value(), modelById(s.ctx.doc, r.value())->extremes.front().id});
  return r;
}

Result<> Editor::renameModel(const std::string& modelId, std::string name) {
  const DocumentModel* m = modelById(s_->ctx.doc, modelId);
  if (!m) return noModel(modelId);
  if (name.empty()) return refuse("a model needs a name");
  ModelHeader before = headerOf(*m), after = before;
  after.name = std::move(name);
  return s_->commitPlan(fromSteps(s_->ctx.doc, ModelSteps{step::SetHeader{modelId, before, after}}, "Rename model"))
      .withoutValue();
}

Result<> Editor::deleteModel(const std::string& modelId) {
  return s_->commitPlan(planDeleteModel(s_->ctx.doc, modelId)).withoutValue();
}

Result<std::string> Editor::commitEdit(EditPlan plan) { return s_->commitPlan(std::move(plan)); }

Result<> Editor::setModelBlend(const std::string& modelId, BlendMode blend) {
  const DocumentModel* m = modelById(s_->ctx.doc, modelId);
  if (!m) return noModel(modelId);
  ModelHeader before = headerOf(*m), after = before;
  after.blend = blend;
  return s_->commitPlan(fromSteps(s_->ctx.doc, ModelSteps{step::SetHeader{modelId, before, after}}, "Blend"))
      .withoutValue();
}

Result<std::string> Editor::addChannel(const std::string& modelId, std::string name, double min, double max,
                              double defaultValue) {
  Document& doc = s_->ctx.doc;
  const DocumentModel* m = modelById(doc, modelId);
  if (!m) return noModel(modelId);
  Document ids;
  ids.nextId = doc.nextId;
  const std::string id = ids.newId('c');
  EditPlan p = fromSteps(doc, planAddChannel(*m, id, std::move(name), min, max, defaultValue), "Add channel");
  if (!p) return p.refusal();
  p.value().edit.nextIdAfter = ids.nextId;
  p.value().id = id;
  return s_->commitPlan(std::move(p));
}

Result<> Editor::renameChannel(const std::string& modelId, const std::string& channelId, std::string name) {
  const DocumentModel* m = modelById(s_->ctx.doc, modelId);
  if (!m) return noModel(modelId);
  return s_->commitPlan(fromSteps(s_->ctx.doc, planRenameChannel(*m, channelId, std::move(name)), "Rename channel"))
      .withoutValue();
}

Result<> Editor::removeChannel(const std::string& modelId, const std::string& channelId) {
  return s_->commitPlan(planRemoveChannelEverywhere(s_->ctx.doc, modelId, channelId)).withoutValue();
}

Result<std::string> Editor::addPart(const std::string& modelId, std::string name) {
  Document& doc = s_->ctx.doc;
  const DocumentModel* m = modelById(doc, modelId);
  if (!m) return noModel(modelId);
  Document ids;
  ids.nextId = doc.nextId;
  const std::string id = ids.newId('p');
  EditPlan p = fromSteps(doc, planAddPart(*m, id, std::move(name)), "Add part");
  if (!p) return p.refusal();
  p.value().edit.nextIdAfter = ids.nextId;
  p.value().id = id;
  return s_->commitPlan(std::move(p));
}

Result<> Editor::renamePart(const std::string& modelId, const std::string& partId, std::string name) {
  const DocumentModel* m = modelById(s_->ctx.doc, modelId);
  if (!m) return noModel(modelId);
  return s_->commitPlan(fromSteps(s_->ctx.doc, planRenamePart(*m, partId, std::move(name)), "Rename part"))
      .withoutValue();
}

Result<> Editor::deletePart(const std::string& modelId, const std::string& partId) {
  const DocumentModel* m = modelById(s_->ctx.doc, modelId);
  if (!m) return noModel(modelId);
  Result<std::string> r = s_->commitPlan(fromSteps(s_->ctx.doc, planDeletePart(*m, partId), "Delete part"));
  if (r.ok() && s_->ctx.currentPart == partId) s_->ctx.currentPart.clear();
  return r.withoutValue();
}

Result<> Editor::assignSelectionToPart(const std::string& partId) {
  const DrawingRef& t = s_->ctx.target;
  if (t.isSketch()) return refuse("the sketch layer has no parts");
  return s_->onDrawing([&]() -> Result<> {
    const DocumentModel* m = modelById(s_->ctx.doc, t.modelId);
    if (!m) return noModel(t.modelId);
    return s_->commitPlan(fromSteps(s_->ctx.doc, planAssignToPart(*m, s_->ctx.selection, partId), "Assign to part"))
        .withoutValue();
  });
}

Result<std::string> Editor::createExtreme(const std::string& modelId, std::vector<double> coords) {
  Document& doc = s_->ctx.doc;
  const DocumentModel* m = modelById(doc, modelId);
  if (!m) return noModel(modelId);
  Document ids;
  ids.nextId = doc.nextId;
  const std::string id = ids.newId('e');
  // The in-between there as it is drawn (a model without extremes starts with an empty one).
  EditPlan p = fromSteps(doc, m->extremes.empty() ? planCreateExtreme(*m, id, std::move(coords))
                                                  : planInbetweenExtreme(*m, id, std::move(coords), draftCache(s_->ctx, *m)),
                         "New extreme");
  if (!p) return p.refusal();
  p.value().edit.nextIdAfter = ids.nextId;
  p.value().id = id;
  Result<std::string> r = s_->commitPlan(std::move(p));
  if (r.ok()) setTarget({modelId, r.value()});
  return r;
}

Result<> Editor::moveExtreme(const std::string& modelId, const std::string& extremeId, std::vector<double> coords) {
  const DocumentModel* m = modelById(s_->ctx.doc, modelId);
  if (!m) return noModel(modelId);
  return s_->commitPlan(fromSteps(s_->ctx.doc, planMoveExtreme(*m, extremeId, std::move(coords)), "Move extreme"))
      .withoutValue();
}

Result<> Editor::deleteExtreme(const std::string& modelId, const std::string& extremeId) {
  const DocumentModel* m = modelById(s_->ctx.doc, modelId);
  if (!m) return noModel(modelId);
  return s_->commitPlan(fromSteps(s_->ctx.doc, planDeleteExtreme(*m, extremeId), "Delete extreme")).withoutValue();
}

template <class Plan>
Result<> Editor::onTargetOrExtreme(const DrawingRef& extreme, Plan plan) {
  // The in-between drawn on goes in as its extreme first when the change is to it.
  auto commit = [&]() -> Result<> {
    const DocumentModel* m = modelById(s_->ctx.doc, extreme.modelId);
    if (!m) return noModel(extreme.modelId);
    return s_->commitPlan(plan(*m)).withoutValue();
  };
  if (s_->ctx.onDraft() && extreme == s_->ctx.target) return s_->onDrawing(commit);
  return commit();
}

Result<> Editor::movePartInOrder(const DrawingRef& extreme, const std::string& partId, std::size_t position) {
  return onTargetOrExtreme(extreme, [&](const DocumentModel& m) {
    return fromSteps(s_->ctx.doc, planMovePart(m, extreme.extremeId, partId, position), "Sorting order");
  });
}

Result<> Editor::moveCurveInOrder(const DrawingRef& extreme, const std::string& curveId, std::size_t position) {
  return onTargetOrExtreme(extreme, [&](const DocumentModel& m) {
    return fromSteps(s_->ctx.doc, planMoveCurve(m, extreme.extremeId, curveId, position), "Sorting order");
  });
}

Result<> Editor::setCurveVisible(const DrawingRef& extreme, const std::string& curveId, bool visible) {
  return onTargetOrExtreme(extreme, [&](const DocumentModel& m) {
    return fromSteps(s_->ctx.doc, planSetVisible(m, extreme.extremeId, curveId, visible), visible ? "Show curve" : "Hide curve");
  });
}


Result<std::string> Editor::addInstance(const std::string& modelId, glm::dvec3 position, Orientation orientation) {
  return s_->commitPlan(planAddInstance(s_->ctx.doc, modelId, position, orientation));
}
Result<> Editor::placeInstance(const std::string& instanceId, glm::dvec3 position, Orientation orientation) {
  return s_->commitPlan(planPlaceInstance(s_->ctx.doc, instanceId, position, orientation)).withoutValue();
}
Result<> Editor::removeInstance(const std::string& instanceId) {
  return s_->commitPlan(planRemoveInstance(s_->ctx.doc, instanceId)).withoutValue();
}
Result<> Editor::setKey(const TrackTarget& target, Key key) {
  return s_->commitPlan(planSetKey(s_->ctx.doc, target, key)).withoutValue();
}
Result<> Editor::deleteKey(const TrackTarget& target, double frame) {
  return s_->commitPlan(planDeleteKey(s_->ctx.doc, target, frame)).withoutValue();
}
Result<> Editor::moveKey(const TrackTarget& target, double fromFrame, double toFrame) {
  return s_->commitPlan(planMoveKey(s_->ctx.doc, target, fromFrame, toFrame)).withoutValue();
}
Result<> Editor::setFps(int fps) { return s_->commitPlan(planSetFps(s_->ctx.doc, fps)).withoutValue(); }
Result<> Editor::setFrameCount(int frames) {
  return s_->commitPlan(planSetFrameCount(s_->ctx.doc, frames)).withoutValue();
}
Result<> Editor::setCamera(const Camera& camera) {
  return s_->commitPlan(planSetCamera(s_->ctx.doc, camera)).withoutValue();
}

}  // namespace ink
