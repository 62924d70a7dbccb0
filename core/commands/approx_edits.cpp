// The approx edits of objects and poses (approx_edits.hpp); paint in approx_paint_edits.cpp,
// silhouettes and the new extreme from a pose in approx_silhouette_edits.cpp.
#include "core/commands/approx_edits.hpp"

#include <algorithm>
#include <limits>
#include <unordered_set>

#include <glm/mat3x3.hpp>

#include "core/approx/object_pose.hpp"
#include "core/approx/paint_particles.hpp"
#include "core/approx/posed_objects.hpp"
#include "core/commands/approx_edit_support.hpp"
#include "core/commands/extreme_ops.hpp"
#include "core/doc/name_limit.hpp"

namespace ink {

namespace approx_edit {

Result<const DocumentModel*> modelFor(const Document& doc, const std::string& modelId) {
  auto i = modelIndex(doc.models, modelId);
  if (!i) return refuse("no model " + modelId);
  const DocumentModel& m = doc.models[*i];
  if (m.gas.isGas) return refuse("a phenomenon cannot hold approximate 3D objects");
  if (m.tree.isTree) return refuse("a tree cannot hold approximate 3D objects");
  return &m;
}

Result<const DocumentModel*> modelWithObjects(const Document& doc, const std::string& modelId) {
  Result<const DocumentModel*> m = modelFor(doc, modelId);
  if (m && m.value()->approx.empty()) return refuse("the model has no 3D objects: draw one with New object first");
  return m;
}

std::optional<std::size_t> objectIndex(const ApproxSpec& spec, const std::string& objectId) {
  for (std::size_t i = 0; i < spec.objects.size(); ++i)
    if (spec.objects[i].id == objectId) return i;
  return std::nullopt;
}

Result<ModelSteps> withSpec(const DocumentModel& m, ModelSteps steps, ApproxSpec after) {
  std::vector<DocumentModel> models{m};
  if (!applySteps(models, steps)) return refuse("the edit does not apply to the model as it is");
  if (std::optional<ApproxProblem> p = checkApprox(after, models[0])) return refuse("approx." + p->path() + ": " + p->why);
  if (after == m.approx && steps.empty()) return refuse("nothing to change");
  steps.push_back(step::SetApprox{m.id, m.approx, std::move(after)});
  return steps;
}

EditPlan specEdit(const Document& doc, const DocumentModel& m, ApproxSpec after, std::string label, ModelSteps steps) {
  Result<ModelSteps> s = withSpec(m, std::move(steps), std::move(after));
  if (!s) return s.refusal();
  PlannedEdit p;
  p.edit = modelEdit(doc, std::move(s).value(), std::move(label));
  return p;
}

}  // namespace approx_edit

using namespace approx_edit;

namespace {

std::string freshObjectName(const ApproxSpec& spec) {
  for (int n = 1;; ++n) {
    std::string name = "Object " + std::to_string(n);
    if (std::none_of(spec.objects.begin(), spec.objects.end(), [&](const ApproxObject& o) { return o.name == name; }))
      return name;
  }
}

bool isIdentity(const Transform3& t) { return t == Transform3{}; }

/// The mesh of `o` (its shape, depth and source), or why it does not build.
Result<ApproxMesh> meshOf(const ApproxObject& o) {
  Result<ApproxMesh> m = buildApproxObject(o);
  if (!m) return refuse("the outline does not make an object: " + m.error());
  return m;
}

/// Every particle of object `index` re-projected from `before` onto `after`.
void reprojectAll(ApproxSpec& spec, std::size_t index, const ApproxMesh& before, const ApproxMesh& after) {
  for (PaintStroke& s : spec.paint) reprojectParticles(before, after, std::uint32_t(index), s.particles);
}

}  // namespace

EditPlan planNewApproxObject(const Document& doc, const std::string& modelId, const std::string& extremeId,
                             Stroke drawn) {
  Result<const DocumentModel*> found = modelFor(doc, modelId);
  if (!found) return found.refusal();
  const DocumentModel& m = *found.value();
  if (!m.extremeIndex(extremeId)) return refuse("the model has no extreme " + extremeId);
  const ApproxSpec& spec = m.approx;
  if (spec.objects.size() >= kMaxApproxObjects)
    return refuse("a model holds at most " + std::to_string(kMaxApproxObjects) + " objects");
  if (!drawn.closed) return refuse("an object is drawn as a closed form: end the stroke where it began");
  Document ids;
  ids.nextId = doc.nextId;
  ApproxObject o;
  o.id = ids.newId('o');
  o.name = freshObjectName(spec);
  drawn.visible = true;
  if (drawn.id.empty()) drawn.id = o.id + "-outline";
  o.source = std::move(drawn);
  Result<ApproxMesh> mesh = meshOf(o);
  if (!mesh) return mesh.refusal();
  const glm::dvec3 centre(mesh.value().centre);
  ApproxSpec after = spec;
  if (after.objects.empty()) after.pivot = {centre.x, centre.y, 0};
  after.objects.push_back(std::move(o));
  for (ApproxPose& pose : after.poses) {
    Transform3 t;
    // Where the drawn extreme turns or moves the model, the object still appears where it was
    // drawn: its centre taken back through the model's map there (its turn stays the model's).
    if (pose.extremeId == extremeId && !isIdentity(pose.model)) {
      pose.objects.push_back(t);
      const ObjectToView place = objectToView(pose, pose.objects.size() - 1, centre, after.pivot);
      const double det = glm::determinant(place.linear);
      if (std::abs(det) > 1e-12) t.translate = glm::inverse(place.linear) * (centre - place.offset) - centre;
      pose.objects.back() = t;
      continue;
    }
    pose.objects.push_back(t);
  }
  PlannedEdit p;
  p.id = after.objects.back().id;
  EditPlan e = specEdit(doc, m, std::move(after), "New object");
  if (!e) return e;
  e.value().id = p.id;
  e.value().edit.nextIdBefore = doc.nextId;
  e.value().edit.nextIdAfter = ids.nextId;
  return e;
}

EditPlan planRedrawApproxObject(const Document& doc, const std::string& modelId, const std::string& objectId,
                                Stroke drawn, const std::vector<ApproxMesh>& meshes, const std::string& drawnIn) {
  Result<const DocumentModel*> found = modelWithObjects(doc, modelId);
  if (!found) return found.refusal();
  const DocumentModel& m = *found.value();
  auto i = objectIndex(m.approx, objectId);
  if (!i) return refuse("no object " + objectId);
  if (meshes.size() != m.approx.objects.size()) return refuse("the objects' meshes are out of date");
  if (const ApproxPose* pose = drawnIn.empty() ? nullptr : m.approx.poseOf(drawnIn)) {
    const bool moved = !isIdentity(pose->model) || (*i < pose->objects.size() && !isIdentity(pose->objects[*i]));
    if (moved)
      return refuse("redraw " + m.approx.objects[*i].name +
                    "'s outline in an extreme where it is at rest: this one turns, moves or scales it");
  }
  if (!drawn.closed) return refuse("an outline is drawn as a closed form: end the stroke where it began");
  ApproxSpec after = m.approx;
  ApproxObject& o = after.objects[*i];
  drawn.visible = true;
  if (drawn.id.empty()) drawn.id = o.source.id;
  o.source = std::move(drawn);
  Result<ApproxMesh> mesh = meshOf(o);
  if (!mesh) return mesh.refusal();
  reprojectAll(after, *i, meshes[*i], mesh.value());
  return specEdit(doc, m, std::move(after), "Redraw " + o.name);
}

EditPlan planSetApproxObject(const Document& doc, const std::string& modelId, const std::string& objectId,
                             const ApproxObjectChange& change, const std::vector<ApproxMesh>& meshes) {
  Result<const DocumentModel*> found = modelWithObjects(doc, modelId);
  if (!found) return found.refusal();
  const DocumentModel& m = *found.value();
  auto i = objectIndex(m.approx, objectId);
  if (!i) return refuse("no object " + objectId);
  ApproxSpec after = m.approx;
  ApproxObject& o = after.objects[*i];
  if (change.name) {
    if (change.name->empty()) return refuse("an object needs a name");
    if (change.name->size() > kMaxNameBytes) return refuse("an object's name is at most " + std::to_string(kMaxNameBytes) + " bytes");
    o.name = *change.name;
  }
  if (change.shape) o.shape = *change.shape;
  if (change.depth) {
    if (std::string why = outsideApproxRule(*change.depth, kApproxDepth); !why.empty()) return refuse(why);
    o.depth = *change.depth;
  }
  const ApproxObject& before = m.approx.objects[*i];
  if (o.shape != before.shape || o.depth != before.depth) {
    if (meshes.size() != m.approx.objects.size()) return refuse("the objects' meshes are out of date");
    Result<ApproxMesh> mesh = meshOf(o);
    if (!mesh) return mesh.refusal();
    reprojectAll(after, *i, meshes[*i], mesh.value());
  }
  if (after == m.approx) return refuse("the object already is so");
  return specEdit(doc, m, std::move(after), "Object " + before.name);
}

EditPlan planSetApproxTransform(const Document& doc, const std::string& modelId, const std::string& extremeId,
                                const std::string& objectId, const Transform3& t) {
  Result<const DocumentModel*> found = modelWithObjects(doc, modelId);
  if (!found) return found.refusal();
  const DocumentModel& m = *found.value();
  auto e = m.extremeIndex(extremeId);
  if (!e) return refuse("the model has no extreme " + extremeId);
  std::optional<std::size_t> i;
  if (!objectId.empty() && !(i = objectIndex(m.approx, objectId))) return refuse("no object " + objectId);
  if (std::optional<ApproxProblem> p = checkTransform(t)) return refuse(p->path() + ": " + p->why);
  ApproxSpec after = m.approx;
  if (!after.poseOf(extremeId)) {
    // From the nearest extreme that has a pose, so turning a copy starts from where it was.
    ApproxPose start = restPose(after, extremeId);
    double best = std::numeric_limits<double>::infinity();
    for (const ApproxPose& p : after.poses) {
      auto k = m.extremeIndex(p.extremeId);
      if (!k) continue;
      const double d = channelDistance(m, m.extremes[*e].coords, m.extremes[*k].coords);
      if (d < best) best = d, start = p, start.extremeId = extremeId;
    }
    after.poses.push_back(std::move(start));
  }
  ApproxPose& pose = *std::find_if(after.poses.begin(), after.poses.end(),
                                   [&](const ApproxPose& p) { return p.extremeId == extremeId; });
  (i ? pose.objects[*i] : pose.model) = t;
  if (after == m.approx) return refuse("the transform already is so");
  return specEdit(doc, m, std::move(after), i ? "Move " + m.approx.objects[*i].name : "Move the objects");
}

EditPlan planDeleteApproxObject(const Document& doc, const std::string& modelId, const std::string& objectId) {
  Result<const DocumentModel*> found = modelWithObjects(doc, modelId);
  if (!found) return found.refusal();
  const DocumentModel& m = *found.value();
  auto i = objectIndex(m.approx, objectId);
  if (!i) return refuse("no object " + objectId);
  ApproxSpec after = m.approx;
  const std::string name = after.objects[*i].name;
  after.objects.erase(after.objects.begin() + std::ptrdiff_t(*i));
  for (ApproxPose& p : after.poses)
    if (*i < p.objects.size()) p.objects.erase(p.objects.begin() + std::ptrdiff_t(*i));
  for (PaintStroke& s : after.paint) {
    std::erase_if(s.particles, [&](const SurfaceParticle& x) { return x.object == *i; });
    for (SurfaceParticle& x : s.particles)
      if (x.object > *i) --x.object;
  }
  std::erase_if(after.paint, [](const PaintStroke& s) { return s.particles.empty(); });
  std::erase_if(after.silhouettes, [&](const SilhouetteCurve& c) { return c.objectId == objectId; });
  if (after.objects.empty()) after = ApproxSpec{};
  return specEdit(doc, m, std::move(after), "Delete " + name);
}

std::optional<ApproxSpec> approxWithoutDangling(const DocumentModel& m) {
  if (m.approx.empty()) return std::nullopt;
  std::unordered_set<std::string> curves;
  for (const Extreme& e : m.extremes)
    for (const Stroke& c : e.curves) curves.insert(c.id);
  ApproxSpec after = m.approx;
  std::erase_if(after.poses, [&](const ApproxPose& p) { return !m.extremeIndex(p.extremeId); });
  for (PaintStroke& s : after.paint)
    if (!s.primitive.empty() && !curves.count(s.primitive)) s.primitive.clear();
  std::erase_if(after.silhouettes, [&](const SilhouetteCurve& c) { return !curves.count(c.curveId); });
  if (after == m.approx) return std::nullopt;
  return after;
}

void keepApproxReferences(const Document& doc, Edit& edit) {
  bool any = false;
  for (const DocumentModel& m : doc.models) any |= !m.approx.empty();
  for (const ModelStep& s : edit.modelSteps) any |= std::holds_alternative<step::InsertModel>(s);
  if (!any) return;
  std::vector<DocumentModel> models = doc.models;
  if (!applySteps(models, edit.stepsBefore)) return;  // committing refuses it anyway
  if (!applySteps(models, edit.modelSteps)) return;
  for (const DocumentModel& m : models)
    if (std::optional<ApproxSpec> after = approxWithoutDangling(m))
      edit.modelSteps.push_back(step::SetApprox{m.id, m.approx, std::move(*after)});
}

}  // namespace ink
