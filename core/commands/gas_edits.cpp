#include "core/commands/gas_edits.hpp"

#include <algorithm>

#include "core/anim/camera_output.hpp"
#include "core/anim/projection.hpp"

namespace ink {

namespace {

Result<const DocumentModel*> phenomenon(const Document& doc, const std::string& modelId) {
  auto i = modelIndex(doc.models, modelId);
  if (!i) return refuse("no model " + modelId);
  if (!doc.models[*i].gas.isGas) return refuse("model " + modelId + " is not a phenomenon");
  return &doc.models[*i];
}

std::string freshName(const std::vector<DocumentModel>& models) {
  for (int n = 1;; ++n) {
    std::string name = "Phenomenon " + std::to_string(n);
    if (std::none_of(models.begin(), models.end(), [&](const DocumentModel& m) { return m.name == name; })) return name;
  }
}

GasComponentStatus statusIn(const std::vector<DocumentModel>& models, const std::string& self, const std::string& id) {
  if (id == self) return GasComponentStatus::Itself;
  auto i = modelIndex(models, id);
  if (!i) return GasComponentStatus::Missing;
  if (models[*i].gas.isGas) return GasComponentStatus::Phenomenon;
  if (models[*i].tree.isTree) return GasComponentStatus::Tree;
  return GasComponentStatus::Ordinary;
}

std::vector<std::string> partIdsOf(const DocumentModel& m) {
  std::vector<std::string> out;
  for (const Part& p : m.parts) out.push_back(p.id);
  return out;
}

/// Where the camera sees the middle of its field at the depth that draws a model at its size.
glm::dvec3 fieldMiddle(const Camera& camera) {
  const CameraView view = cameraView(camera);
  const double z = camera.position.z + view.focalLength;
  if (auto at = pictureToPlane(view, kFieldCentre, z)) return {at->x, at->y, z};
  return {camera.position.x, camera.position.y, 0};
}

}  // namespace

std::optional<GasProblem> checkGasInProject(const Document& doc, const DocumentModel& m, const GasSpec& spec) {
  if (std::optional<GasProblem> p = checkGasNumbers(spec)) return p;
  return checkGasReferences(spec, partIdsOf(m),
                            [&](const std::string& id) { return statusIn(doc.models, m.id, id); });
}

EditPlan planNewPhenomenon(const Document& doc) {
  Document ids;
  ids.nextId = doc.nextId;
  DocumentModel m = makeDocumentModel(ids.newId('m'), freshName(doc.models));
  m.channels.push_back({kAgeChannelId, "Age", ChannelKind::Custom, 0, 100, 0, {}});
  for (const char* name : {kBoundaryAName, kBoundaryBName, kAccelerationName}) m.parts.push_back({ids.newId('p'), name, {}});
  m.gas.isGas = true;
  m.gas.boundaryA = m.parts[0].id;
  m.gas.boundaryB = m.parts[1].id;
  m.gas.acceleration = m.parts[2].id;
  Extreme rest;
  rest.id = ids.newId('e');
  rest.coords = m.defaultCoords();
  m.extremes.push_back(std::move(rest));
  Instance in;
  in.id = ids.newId('i');
  in.modelId = m.id;
  in.position = fieldMiddle(doc.scene.camera);
  PlannedEdit p;
  p.id = m.id;
  p.edit = modelEdit(doc, {step::InsertModel{doc.models.size(), std::move(m)}}, "New phenomenon");
  p.edit.nextIdAfter = ids.nextId;
  p.edit.sceneBefore = doc.scene;
  p.edit.sceneAfter = doc.scene;
  p.edit.sceneAfter->instances.push_back(std::move(in));
  return p;
}

EditPlan planSetGasSpec(const Document& doc, const std::string& modelId, GasSpec after) {
  Result<const DocumentModel*> m = phenomenon(doc, modelId);
  if (!m) return m.refusal();
  after.isGas = true;
  if (std::optional<GasProblem> problem = checkGasInProject(doc, *m.value(), after))
    return refuse(problem->path() + ": " + problem->why);
  if (after == m.value()->gas) return refuse("the phenomenon already has these settings");
  PlannedEdit p;
  p.edit = modelEdit(doc, {step::SetGas{modelId, m.value()->gas, std::move(after)}}, "Phenomenon settings");
  return p;
}

EditPlan planClearGasPart(const Document& doc, const std::string& modelId, const std::string& partId) {
  Result<const DocumentModel*> found = phenomenon(doc, modelId);
  if (!found) return found.refusal();
  const DocumentModel& m = *found.value();
  const GasSpec& g = m.gas;
  if (partId.empty() || (partId != g.boundaryA && partId != g.boundaryB && partId != g.acceleration))
    return refuse("part " + partId + " is not one of the phenomenon's path parts");
  auto part = std::find_if(m.parts.begin(), m.parts.end(), [&](const Part& x) { return x.id == partId; });
  if (part == m.parts.end()) return refuse("the phenomenon has no part " + partId);
  if (part->curveIds.empty()) return refuse("the part " + part->name + " has no curve yet: draw it");
  ModelSteps steps;
  for (std::size_t k = part->curveIds.size(); k-- > 0;)
    steps.push_back(step::LeavePart{m.id, partId, part->curveIds[k], k});
  for (const Extreme& e : m.extremes)
    for (std::size_t i = e.curves.size(); i-- > 0;)
      if (std::find(part->curveIds.begin(), part->curveIds.end(), e.curves[i].id) != part->curveIds.end())
        steps.push_back(step::RemoveCurve{m.id, e.id, i, e.curves[i]});
  PlannedEdit p;
  p.edit = modelEdit(doc, std::move(steps), "Clear " + part->name);
  return p;
}

void keepGasReferences(const Document& doc, PlannedEdit& p) {
  std::vector<DocumentModel> models = doc.models;
  if (!applySteps(models, p.edit.modelSteps)) return;  // committing refuses it anyway
  for (const DocumentModel& m : models) {
    if (!m.gas.isGas) continue;
    GasSpec after = m.gas;
    const std::vector<std::string> parts = partIdsOf(m);
    for (std::string* id : {&after.boundaryA, &after.boundaryB, &after.acceleration})
      if (std::find(parts.begin(), parts.end(), *id) == parts.end()) id->clear();
    for (std::vector<std::string>* list : {&after.components, &after.speedlines, &after.afterPhysics})
      std::erase_if(*list, [&](const std::string& id) {
        return statusIn(models, m.id, id) != GasComponentStatus::Ordinary;
      });
    if (!(after == m.gas)) p.edit.modelSteps.push_back(step::SetGas{m.id, m.gas, std::move(after)});
  }
}

}  // namespace ink
