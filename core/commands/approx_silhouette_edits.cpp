// Inking from the objects (dissertation 5.3.2, the "silhouette copy and re-edit tool"): the
// posed objects' visible outline runs copied into an extreme as curves of the model, and a new
// extreme made from the current one with its pose, to turn the objects and copy again
// (approx_edits.hpp).
#include <algorithm>

#include "core/approx/posed_objects.hpp"
#include "core/approx/silhouette.hpp"
#include "core/commands/approx_edit_support.hpp"
#include "core/commands/extreme_ops.hpp"

namespace ink {

using namespace approx_edit;

namespace {

/// The model as the steps planned so far leave it: each step applied as it is planned, so the
/// next one's indices are right.
struct Planned {
  std::vector<DocumentModel> models;
  ModelSteps steps;
  DocumentModel& m() { return models.front(); }
  void add(ModelStep s) {
    if (applyStep(models, s)) steps.push_back(std::move(s));
  }
};

Stroke silhouetteCurve(std::string id, const SilhouetteRun& run) {
  Stroke c;
  c.id = std::move(id);
  c.device = Device::Pen;
  c.closed = run.closed;
  c.style.color = Rgba{0.1f, 0.1f, 0.12f, 1};
  c.style.fill.reset();
  c.style.pressure.enabled = false;
  c.style.pressure.minWidth = c.style.pressure.maxWidth = kSilhouetteWidth;
  c.fit.tolerance = kSilhouetteTolerance;
  c.path = fitSilhouette(run, kSilhouetteTolerance, kSilhouetteWidth);
  return c;
}

/// The part named after the object (made when missing); its id.
std::string partFor(Planned& p, Document& ids, const std::string& name) {
  for (const Part& part : p.m().parts)
    if (part.name == name) return part.id;
  ModelHeader before = headerOf(p.m()), after = before;
  after.parts.push_back({ids.newId('p'), name, {}});
  const std::string id = after.parts.back().id;
  p.add(step::SetHeader{p.m().id, std::move(before), std::move(after)});
  return id;
}

}  // namespace

EditPlan planCopySilhouettes(const Document& doc, const std::string& modelId, const std::string& extremeId,
                             const std::vector<ApproxMesh>& meshes) {
  Result<const DocumentModel*> found = modelWithObjects(doc, modelId);
  if (!found) return found.refusal();
  const DocumentModel& m = *found.value();
  if (!m.extremeIndex(extremeId)) return refuse("the model has no extreme " + extremeId);
  if (meshes.size() != m.approx.objects.size()) return refuse("the objects' meshes are out of date");
  const std::vector<SilhouetteRun> runs = silhouettes(posedObjects(m.approx, meshes, extremeId));
  Document ids;
  ids.nextId = doc.nextId;
  Planned p{{m}, {}};
  ApproxSpec after = m.approx;
  std::vector<std::string> copied;
  for (const SilhouetteRun& run : runs) {
    if (run.object >= after.objects.size()) continue;
    const ApproxObject& o = after.objects[run.object];
    auto record = std::find_if(after.silhouettes.begin(), after.silhouettes.end(), [&](const SilhouetteCurve& c) {
      return c.objectId == o.id && c.rank == run.rank;
    });
    const std::string id = record != after.silhouettes.end() ? record->curveId : ids.newStrokeId();
    Stroke curve = silhouetteCurve(id, run);
    if (curve.path.segmentCount() == 0) continue;
    copied.push_back(id);
    const Extreme& e = p.m().extremes[*p.m().extremeIndex(extremeId)];
    if (auto at = curveIndex(e, id)) {
      // Copied again: the new outline in place of the old, where it stands in the drawing order.
      p.add(step::RemoveCurve{m.id, extremeId, *at, e.curves[*at]});
      p.add(step::InsertCurve{m.id, extremeId, *at, std::move(curve)});
      continue;
    }
    p.add(step::InsertCurve{m.id, extremeId, e.curves.size(), std::move(curve)});
    for (const Extreme& x : m.extremes) {
      const Extreme& now = p.m().extremes[*p.m().extremeIndex(x.id)];
      if (x.id != extremeId && !curveIndex(now, id))
        p.add(step::InsertHiddenCopy{m.id, x.id, extremeId, id, now.curves.size()});
    }
    const std::string part = partFor(p, ids, o.name);
    const Part* joined = nullptr;
    for (const Part& q : p.m().parts)
      if (q.id == part) joined = &q;
    if (joined && !p.m().partOf(id)) p.add(step::JoinPart{m.id, part, id, joined->curveIds.size()});
    if (record == after.silhouettes.end()) after.silhouettes.push_back({o.id, run.rank, id});
  }
  // A recorded outline this view does not show (a run now hidden or too short) is hidden here.
  const Extreme& e = p.m().extremes[*p.m().extremeIndex(extremeId)];
  for (const SilhouetteCurve& c : after.silhouettes) {
    if (std::find(copied.begin(), copied.end(), c.curveId) != copied.end()) continue;
    if (auto at = curveIndex(e, c.curveId); at && e.curves[*at].visible)
      p.add(step::SetVisible{m.id, extremeId, *at, true, false});
  }
  if (copied.empty()) return refuse("no outline of the objects is visible in this extreme");
  Result<ModelSteps> steps = withSpec(m, std::move(p.steps), std::move(after));
  if (!steps) return steps.refusal();
  PlannedEdit plan;
  plan.edit = modelEdit(doc, std::move(steps).value(), "Copy silhouettes");
  plan.edit.nextIdBefore = doc.nextId;
  plan.edit.nextIdAfter = ids.nextId;
  return plan;
}

EditPlan planNewExtremeFromPose(const Document& doc, const std::string& modelId, const std::string& fromExtremeId,
                                std::vector<double> coords) {
  Result<const DocumentModel*> found = modelWithObjects(doc, modelId);
  if (!found) return found.refusal();
  const DocumentModel& m = *found.value();
  auto from = m.extremeIndex(fromExtremeId);
  if (!from) return refuse("the model has no extreme " + fromExtremeId);
  Document ids;
  ids.nextId = doc.nextId;
  const std::string id = ids.newId('e');
  StepsPlan made = planCreateExtreme(m, id, std::move(coords));
  if (!made) return made.refusal();
  ModelSteps steps = std::move(made).value();
  // The current extreme's curves, not the nearest one's: the copy is re-edited from this pose.
  std::get<step::InsertExtreme>(steps.front()).extreme.curves = m.extremes[*from].curves;
  ApproxSpec after = m.approx;
  if (const ApproxPose* pose = m.approx.poseOf(fromExtremeId)) {
    ApproxPose copy = *pose;
    copy.extremeId = id;
    after.poses.push_back(std::move(copy));
  }
  Result<ModelSteps> s = withSpec(m, std::move(steps), std::move(after));
  if (!s) return s.refusal();
  PlannedEdit p;
  p.id = id;
  p.edit = modelEdit(doc, std::move(s).value(), "New extreme from pose");
  p.edit.nextIdBefore = doc.nextId;
  p.edit.nextIdAfter = ids.nextId;
  return p;
}

}  // namespace ink
