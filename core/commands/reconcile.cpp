#include "core/commands/reconcile.hpp"

#include "core/commands/approx_edits.hpp"

#include <algorithm>
#include <unordered_set>

namespace ink {

namespace {

struct Journal {
  std::vector<DocumentModel>& models;
  std::vector<ModelStep> steps;
  void add(ModelStep s) {
    if (applyStep(models, s)) steps.push_back(std::move(s));
  }
};

DocumentModel* modelOf(std::vector<DocumentModel>& models, const std::string& id) {
  auto i = modelIndex(models, id);
  return i ? &models[*i] : nullptr;
}

/// Index just after the last curve of `part` in `e` (other than `except`), if any is there.
std::optional<std::size_t> afterPart(const Extreme& e, const Part& part, const std::string& except) {
  std::unordered_set<std::string> members(part.curveIds.begin(), part.curveIds.end());
  for (std::size_t i = e.curves.size(); i-- > 0;)
    if (e.curves[i].id != except && members.count(e.curves[i].id)) return i + 1;
  return std::nullopt;
}

bool hiddenIn(const Extreme& e, const std::string& id) {
  auto i = curveIndex(e, id);
  return !i || !e.curves[*i].visible;
}

const Part* partById(const DocumentModel& m, const std::string& id) {
  for (const Part& p : m.parts)
    if (p.id == id) return &p;
  return nullptr;
}

void leaveParts(Journal& j, const DocumentModel& m, const std::string& curveId) {
  for (const Part& p : m.parts)
    for (std::size_t k = 0; k < p.curveIds.size(); ++k)
      if (p.curveIds[k] == curveId) {
        j.add(step::LeavePart{m.id, p.id, curveId, k});
        return;
      }
}

/// A curve bound on its own that leaves the model takes its binding with it (a binding to a
/// curve the model no longer has would make the skeleton unsound).
void unbindCurve(Journal& j, const DocumentModel& m, const std::string& curveId) {
  auto named = [&](const BoneBinding& b) { return b.partId.empty() && b.curveId == curveId; };
  if (std::none_of(m.skeleton.bindings.begin(), m.skeleton.bindings.end(), named)) return;
  ModelHeader before = headerOf(m), after = before;
  std::erase_if(after.skeleton.bindings, named);
  j.add(step::SetHeader{m.id, std::move(before), std::move(after)});
}

/// An erased curve: hidden again in E where it was, or out of the model if hidden everywhere else.
void settleErased(Journal& j, const std::string& modelId, const std::string& extremeId,
                  const DrawingDelta& d, const Stroke& gone) {
  DocumentModel* m = modelOf(j.models, modelId);
  bool hiddenElsewhere = true;
  for (const Extreme& x : m->extremes)
    if (x.id != extremeId && !hiddenIn(x, gone.id)) hiddenElsewhere = false;
  if (hiddenElsewhere) {
    for (const Extreme& x : m->extremes)
      if (x.id != extremeId)
        if (auto i = curveIndex(x, gone.id)) j.add(step::RemoveCurve{modelId, x.id, *i, x.curves[*i]});
    leaveParts(j, *modelOf(j.models, modelId), gone.id);
    unbindCurve(j, *modelOf(j.models, modelId), gone.id);
    return;
  }
  // Back after the nearest curve that preceded it and is still in E.
  const Extreme& e = m->extremes[*m->extremeIndex(extremeId)];
  auto at = std::find(d.beforeOrder.begin(), d.beforeOrder.end(), gone.id);
  std::size_t pos = 0;
  while (at != d.beforeOrder.begin()) {
    --at;
    if (auto i = curveIndex(e, *at)) {
      pos = *i + 1;
      break;
    }
  }
  Stroke hidden = gone;
  hidden.visible = false;
  j.add(step::InsertCurve{modelId, extremeId, pos, std::move(hidden)});
}

/// A new curve: into its part, to the end of it in E (unless a piece), hidden copies elsewhere.
void settleNew(Journal& j, const std::string& modelId, const std::string& extremeId,
               const DrawingDelta& d, const std::string& id, const std::string& currentPart,
               std::unordered_map<std::string, std::string>& lastPiece) {
  DocumentModel* m = modelOf(j.models, modelId);
  auto from = d.pieceOf.find(id);
  const std::string* origin = from == d.pieceOf.end() ? nullptr : &from->second;
  const Part* part = origin ? m->partOf(*origin) : partById(*m, currentPart);
  if (part && !m->partOf(id)) {
    std::string pid = part->id;
    j.add(step::JoinPart{modelId, pid, id, part->curveIds.size()});
    m = modelOf(j.models, modelId);
    part = partById(*m, pid);
  }
  std::size_t ei = *m->extremeIndex(extremeId);
  if (!origin && part) {
    const Extreme& e = m->extremes[ei];
    std::size_t cur = *curveIndex(e, id);
    if (auto after = afterPart(e, *part, id)) {
      std::size_t to = *after > cur ? *after - 1 : *after;
      if (to != cur) j.add(step::MoveCurve{modelId, extremeId, cur, to});
    }
  }
  std::string partId = part ? part->id : std::string();
  for (std::size_t xi = 0; xi < m->extremes.size(); ++xi) {
    m = modelOf(j.models, modelId);
    const Extreme& x = m->extremes[xi];
    if (x.id == extremeId) continue;
    std::size_t pos = x.curves.size();
    std::optional<std::size_t> anchor;
    if (origin) {
      auto last = lastPiece.find(x.id + '\n' + *origin);
      anchor = curveIndex(x, last != lastPiece.end() ? last->second : *origin);
    }
    if (anchor) pos = *anchor + 1;
    else if (const Part* p = partById(*m, partId))
      pos = afterPart(x, *p, id).value_or(x.curves.size());
    j.add(step::InsertHiddenCopy{modelId, x.id, extremeId, id, pos});
    if (origin) lastPiece[x.id + '\n' + *origin] = id;
  }
}

}  // namespace

std::vector<ModelStep> reconcile(std::vector<DocumentModel>& models, const std::string& modelId,
                                 const std::string& extremeId, const DrawingDelta& delta,
                                 const std::string& currentPart) {
  Journal j{models, {}};
  DocumentModel* m = modelOf(models, modelId);
  if (!m || !m->extremeIndex(extremeId)) return {};
  std::unordered_set<std::string> addedIds(delta.added.begin(), delta.added.end());
  std::unordered_set<std::string> removedIds;
  for (const Stroke* s : delta.removed) removedIds.insert(s->id);
  // Erased curves in their old order, so each finds its predecessor already back in place.
  std::unordered_map<std::string, const Stroke*> byId;
  for (const Stroke* s : delta.removed) byId[s->id] = s;
  for (const std::string& id : delta.beforeOrder)
    if (auto it = byId.find(id); it != byId.end() && !addedIds.count(id))
      settleErased(j, modelId, extremeId, delta, *it->second);
  std::unordered_map<std::string, std::string> lastPiece;
  for (const std::string& id : delta.added)
    if (!removedIds.count(id)) settleNew(j, modelId, extremeId, delta, id, currentPart, lastPiece);
  // A curve that left the model leaves its paint on top and its silhouette record (chapter 5).
  if (std::optional<ApproxSpec> approx = approxWithoutDangling(*m)) j.add(step::SetApprox{modelId, m->approx, std::move(*approx)});
  return std::move(j.steps);
}

}  // namespace ink
