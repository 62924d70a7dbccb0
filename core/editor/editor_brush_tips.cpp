// The Editor's brush tip commands: add (checked and decoded by makeTip), rename and remove,
// each one undoable edit holding the tip list before and after (Edit::tipsBefore/After).
// Removing a tip also takes it off the strokes painted with it, in the same edit: a saved
// project never names a tip it does not hold, and undo gives the strokes their tip back.
#include <algorithm>

#include "core/brush/brush_tip.hpp"
#include "core/doc/name_limit.hpp"
#include "core/editor/editor_state.hpp"

namespace ink {

namespace {

std::optional<std::size_t> tipIndex(const Document& doc, const std::string& id) {
  for (std::size_t i = 0; i < doc.tips.size(); ++i)
    if (doc.tips[i].id == id) return i;
  return std::nullopt;
}

/// A plan replacing the tip list by `after`.
PlannedEdit tipsPlan(const Document& doc, std::vector<BrushTip> after, std::string label) {
  PlannedEdit p;
  p.edit.label = std::move(label);
  p.edit.nextIdBefore = p.edit.nextIdAfter = doc.nextId;
  p.edit.tipsBefore = doc.tips;
  p.edit.tipsAfter = std::move(after);
  return p;
}

Stroke roundTipped(Stroke s) {
  s.style.brush.tipId.clear();
  return s;
}

/// Adds to `p` the change of every stroke painted with `tipId` to the round tip: the sketch
/// layer's in place (the edit's drawing change), each extreme's curve as a remove and insert
/// at the same place (model steps).
void takeTipOffStrokes(const Document& doc, const std::string& tipId, PlannedEdit& p) {
  std::vector<std::size_t> indices;
  std::vector<Stroke> changed;
  for (std::size_t i = 0; i < doc.strokes.size(); ++i)
    if (doc.strokes[i].style.brush.tipId == tipId) {
      indices.push_back(i);
      changed.push_back(roundTipped(doc.strokes[i]));
    }
  if (!indices.empty()) {
    Edit strokes = replaceStrokesEdit(doc, DrawingRef{}, indices, std::move(changed), p.edit.label);
    p.edit.removed = std::move(strokes.removed);
    p.edit.added = std::move(strokes.added);
  }
  for (const DocumentModel& m : doc.models)
    for (const Extreme& e : m.extremes)
      for (std::size_t i = 0; i < e.curves.size(); ++i)
        if (e.curves[i].style.brush.tipId == tipId) {
          p.edit.modelSteps.push_back(step::RemoveCurve{m.id, e.id, i, e.curves[i]});
          p.edit.modelSteps.push_back(step::InsertCurve{m.id, e.id, i, roundTipped(e.curves[i])});
        }
}

}  // namespace

Result<std::string> Editor::addBrushTip(std::string name, std::string png) {
  Document& doc = s_->ctx.doc;
  if (name.empty()) return refuse("a brush tip needs a name");
  if (name.size() > kMaxNameBytes) return refuse(nameTooLongMessage("a brush tip"));
  if (doc.tips.size() >= kMaxTipsPerProject)
    return refuse("a project can hold at most " + std::to_string(kMaxTipsPerProject) + " brush tips");
  std::size_t held = 0;
  for (const BrushTip& t : doc.tips) held += t.png.size();
  if (png.size() > kMaxTipBytesPerProject - std::min(held, kMaxTipBytesPerProject))
    return refuse("the project's brush tips can hold at most " + std::to_string(kMaxTipBytesPerProject >> 20) +
                   " MiB of PNG together (" + std::to_string(held >> 10) + " KiB are in use)");
  Document ids;
  ids.nextId = doc.nextId;
  Result<BrushTip> made = makeTip(ids.newId('t'), std::move(name), std::move(png));
  if (!made) return made.refusal();
  std::vector<BrushTip> after = doc.tips;
  std::string id = made.value().id;
  after.push_back(std::move(made.value()));
  PlannedEdit p = tipsPlan(doc, std::move(after), "Add brush tip");
  p.edit.nextIdAfter = ids.nextId;
  p.id = std::move(id);
  return s_->commitPlan(std::move(p));
}

Result<> Editor::renameBrushTip(const std::string& tipId, std::string name) {
  const Document& doc = s_->ctx.doc;
  auto i = tipIndex(doc, tipId);
  if (!i) return refuse("no brush tip " + tipId);
  if (name.empty()) return refuse("a brush tip needs a name");
  if (name.size() > kMaxNameBytes) return refuse(nameTooLongMessage("a brush tip"));
  std::vector<BrushTip> after = doc.tips;
  after[*i].name = std::move(name);
  return s_->commitPlan(tipsPlan(doc, std::move(after), "Rename brush tip")).withoutValue();
}

Result<> Editor::removeBrushTip(const std::string& tipId) {
  const Document& doc = s_->ctx.doc;
  auto i = tipIndex(doc, tipId);
  if (!i) return refuse("no brush tip " + tipId);
  std::vector<BrushTip> after = doc.tips;
  after.erase(after.begin() + std::ptrdiff_t(*i));
  PlannedEdit p = tipsPlan(doc, std::move(after), "Remove brush tip");
  takeTipOffStrokes(doc, tipId, p);
  const std::string removed = tipId;  // the caller's string may be the brush's own
  Result<std::string> r = s_->commitPlan(std::move(p));
  // New strokes would name the missing tip too: the brush goes back to the round tip.
  if (r.ok() && s_->ctx.brush.style.brush.tipId == removed) s_->ctx.brush.style.brush.tipId.clear();
  return r.withoutValue();
}

}  // namespace ink
