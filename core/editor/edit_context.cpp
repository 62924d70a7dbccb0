#include "core/editor/edit_context.hpp"

#include <algorithm>
#include <unordered_set>

#include "core/commands/reconcile.hpp"

namespace ink {

std::vector<Stroke>& EditContext::drawing() {
  if (onDraft() && !draft->inDocument) return draft->insert.extreme.curves;
  std::vector<Stroke>* d = drawingOf(doc, target);
  return d ? *d : doc.strokes;
}

const std::vector<Stroke>& EditContext::drawing() const {
  if (onDraft() && !draft->inDocument) return draft->insert.extreme.curves;
  const std::vector<Stroke>* d = drawingOf(doc, target);
  return d ? *d : doc.strokes;
}

void EditContext::realiseDraft() {
  if (!onDraft() || draft->inDocument) return;
  draft->nextIdBefore = doc.nextId;
  // The id was taken from the counter when the in-between was evaluated; take the counter on.
  doc.nextId = std::max(doc.nextId, draft->idCounter + 1);
  auto m = modelIndex(doc.models, draft->modelId);
  draft->insert.index = m ? doc.models[*m].extremes.size() : 0;
  applyStep(doc.models, draft->insert);
  draft->inDocument = true;
  history.noteChange();
}

void EditContext::settleDraft() {
  if (!draft || !draft->inDocument) return;
  revertStep(doc.models, draft->insert);
  doc.nextId = draft->nextIdBefore;
  draft->inDocument = false;
  history.noteChange();
  draft->revision = history.revision();  // the document is as it was evaluated from
}

void EditContext::adoptDraft(Edit& e) {
  if (!draft || !draft->inDocument) return;
  e.stepsBefore.insert(e.stepsBefore.begin(), draft->insert);
  e.nextIdBefore = draft->nextIdBefore;
  madeExtreme = draft->insert.extreme.id;
  draft.reset();
}

void EditContext::commitPlain(Edit e) {
  if (!draft || !draft->inDocument) return history.commit(doc, std::move(e));
  if (e.empty() && e.nextIdBefore == e.nextIdAfter) return;
  applyEdit(doc, e);
  adoptDraft(e);
  history.recordApplied(std::move(e));
}

const std::vector<StrokeExtent>& EditContext::extents() const {
  return extentCache.of(drawing(), history.revision(), target);
}

void EditContext::followHistory(std::uint64_t before, const Edit* e, bool reverted) {
  if (history.revision() == before || !e) return;
  extentCache.applied(*e, reverted);
  extentCache.advance(e->target, before, history.revision());
}

void EditContext::validateTarget() {
  if (onDraft() && modelIndex(doc.models, draft->modelId)) return;
  if (onDraft()) draft.reset();
  if (!drawingOf(doc, target)) target = {};
}

namespace {

std::vector<std::string> idsOf(const std::vector<Stroke>& strokes) {
  std::vector<std::string> ids;
  ids.reserve(strokes.size());
  for (const Stroke& s : strokes) ids.push_back(s.id);
  return ids;
}

/// The target's ids before an edit that is already applied.
std::vector<std::string> idsBefore(const std::vector<Stroke>& after, const Edit& e) {
  std::vector<std::string> ids = idsOf(after);
  for (auto it = e.added.rbegin(); it != e.added.rend(); ++it)
    if (it->index < ids.size()) ids.erase(ids.begin() + std::ptrdiff_t(it->index));
  for (const auto& r : e.removed)
    ids.insert(ids.begin() + std::ptrdiff_t(std::min(r.index, ids.size())), r.stroke.id);
  return ids;
}

}  // namespace

void EditContext::commit(Edit e) {
  e.target = target;
  if (target.isSketch()) {
    std::uint64_t before = history.revision();
    history.commit(doc, std::move(e));
    followHistory(before, history.undoEdit(), false);
    return;
  }
  if (e.empty() && e.nextIdBefore == e.nextIdAfter) return;
  std::vector<std::string> before = idsOf(drawing());
  applyEdit(doc, e);
  DrawingDelta d{std::move(before), {}, {}, std::move(pieceOf)};
  pieceOf.clear();
  for (const auto& r : e.removed) d.removed.push_back(&r.stroke);
  for (const auto& a : e.added) d.added.push_back(a.stroke.id);
  // The edit's own steps (applied with it, e.g. a recolour of the other extremes) come first,
  // then the reconciliation's (applied as it plans): undo reverts them in the reverse order.
  ModelSteps reconciled = reconcile(doc.models, target.modelId, target.extremeId, d, currentPart);
  e.modelSteps.insert(e.modelSteps.end(), std::make_move_iterator(reconciled.begin()),
                      std::make_move_iterator(reconciled.end()));
  adoptDraft(e);
  history.recordApplied(std::move(e));
}

void EditContext::record(Edit e) {
  e.target = target;
  if (!target.isSketch()) {
    DrawingDelta d{idsBefore(drawing(), e), {}, {}, std::move(pieceOf)};
    for (const auto& r : e.removed) d.removed.push_back(&r.stroke);
    for (const auto& a : e.added) d.added.push_back(a.stroke.id);
    e.modelSteps = reconcile(doc.models, target.modelId, target.extremeId, d, currentPart);
    adoptDraft(e);
  }
  pieceOf.clear();
  std::uint64_t before = history.revision();
  bool sketch = target.isSketch();
  history.record(std::move(e));
  // Recording changes no stroke of the sketch layer (reconciling an extreme may change the
  // model's drawings, so those are measured again).
  if (sketch) extentCache.advance(target, before, history.revision());
}

std::vector<std::size_t> EditContext::selectedIndices() const {
  const std::vector<Stroke>& d = drawing();
  // The places found last time, if they still hold the selected ids in order (ids are unique
  // in a drawing, so those are all of them): every overlay and drag frame asks.
  bool same = selectedAt.size() == selection.size();
  for (std::size_t k = 0; same && k < selectedAt.size(); ++k)
    same = selectedAt[k] < d.size() && d[selectedAt[k]].id == selection[k];
  if (same) return selectedAt;
  std::unordered_set<std::string> ids(selection.begin(), selection.end());
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < d.size() && out.size() < ids.size(); ++i)
    if (ids.count(d[i].id)) out.push_back(i);
  selectedAt = out;
  return out;
}

void EditContext::setSelection(std::vector<std::string> ids) {
  // Keep only visible curves of the target, once each, in drawing order.
  pivot.reset();
  if (ids.empty()) {
    selection.clear();
    return;
  }
  std::unordered_set<std::string> wanted(ids.begin(), ids.end());
  selection.clear();
  for (const Stroke& s : drawing())
    if (s.visible && wanted.count(s.id)) selection.push_back(s.id);
}

void EditContext::selectOne(std::size_t index) {
  pivot.reset();
  selection.clear();
  selectedAt.clear();
  const std::vector<Stroke>& d = drawing();
  if (index >= d.size() || !d[index].visible) return;
  selection.push_back(d[index].id);
  selectedAt.push_back(index);
}

const PointPick& EditContext::pick() const {
  if (!(pickTarget == target)) {
    pickTarget = target;
    pointPick.clear();
    pointPivot.reset();
    restoredGroup.clear();
  }
  if (pickRevision != history.revision()) {
    pointPick = validPick(drawing(), std::move(pointPick));
    pickRevision = history.revision();
  }
  return pointPick;
}

void EditContext::setPick(PointPick p) {
  pickTarget = target;
  pointPick = validPick(drawing(), std::move(p));
  pickRevision = history.revision();
  pointPivot.reset();
  restoredGroup.clear();
}

}  // namespace ink
