// Painting on the objects (dissertation Listing 5.1, top) and deleting a paint stroke
// (approx_edits.hpp).
#include <algorithm>

#include "core/approx/paint_particles.hpp"
#include "core/approx/posed_objects.hpp"
#include "core/brush/dab.hpp"
#include "core/brush/dab_hash.hpp"
#include "core/commands/approx_edit_support.hpp"

namespace ink {

using namespace approx_edit;

namespace {

bool isCurveOf(const DocumentModel& m, const std::string& id) {
  for (const Extreme& e : m.extremes)
    for (const Stroke& c : e.curves)
      if (c.id == id) return true;
  return false;
}

/// The object a primitive is a silhouette copy of, if it is one.
std::optional<std::uint32_t> objectOfSilhouette(const ApproxSpec& spec, const std::string& curveId) {
  for (const SilhouetteCurve& c : spec.silhouettes)
    if (c.curveId == curveId)
      if (auto i = objectIndex(spec, c.objectId)) return std::uint32_t(*i);
  return std::nullopt;
}

}  // namespace

EditPlan planPaintOnObjects(const Document& doc, const std::string& modelId, const std::string& extremeId,
                            Stroke painted, const std::string& primitive, const std::vector<ApproxMesh>& meshes) {
  Result<const DocumentModel*> found = modelFor(doc, modelId);
  if (!found) return found.refusal();
  const DocumentModel& m = *found.value();
  if (m.approx.empty()) return refuse("Paint lands on objects: make one first");
  if (!m.extremeIndex(extremeId)) return refuse("the model has no extreme " + extremeId);
  if (!primitive.empty() && !isCurveOf(m, primitive)) return refuse("the model has no curve " + primitive + " to paint after");
  if (meshes.size() != m.approx.objects.size()) return refuse("the objects' meshes are out of date");
  // The brush's own dabs along the fitted stroke, as the paper showed them while painting.
  if (painted.style.brush.kind == BrushKind::Solid) painted.style.brush.kind = BrushKind::Paint;
  painted.paintDabs.clear();
  Document ids;
  ids.nextId = doc.nextId;
  const std::string id = ids.newStrokeId();
  painted.style.brush.seed = dab::seedOf(id);  // the jitter the live stroke showed (the pen seeds it so)
  std::vector<Dab> dabs;
  appendDabs(painted, dabs);
  std::vector<PaintDab> placed;
  placed.reserve(dabs.size());
  for (const Dab& d : dabs) placed.push_back({d.x, d.y, d.radius, d.opacity, d.angle});
  if (placed.empty()) return refuse("the stroke left no paint (no dabs): paint a longer or wider stroke");
  const std::vector<PosedObject> posed = posedObjects(m.approx, meshes, extremeId);
  Result<std::vector<SurfaceParticle>> particles = particlesFromDabs(placed, posed, objectOfSilhouette(m.approx, primitive));
  if (!particles) return particles.refusal();
  if (particles.value().empty()) return refuse("the stroke left no paint on the objects");
  PaintStroke s;
  s.id = id;
  s.primitive = primitive;
  s.style = painted.style;
  s.particles = std::move(particles).value();
  ApproxSpec after = m.approx;
  after.paint.push_back(std::move(s));
  EditPlan e = specEdit(doc, m, std::move(after), "Paint");
  if (!e) return e;
  e.value().id = id;
  e.value().edit.nextIdBefore = doc.nextId;
  e.value().edit.nextIdAfter = ids.nextId;
  return e;
}

EditPlan planDeletePaintStroke(const Document& doc, const std::string& modelId, const std::string& paintId) {
  Result<const DocumentModel*> found = modelWithObjects(doc, modelId);
  if (!found) return found.refusal();
  const DocumentModel& m = *found.value();
  ApproxSpec after = m.approx;
  const std::size_t before = after.paint.size();
  std::erase_if(after.paint, [&](const PaintStroke& s) { return s.id == paintId; });
  if (after.paint.size() == before) return refuse("no paint stroke " + paintId);
  return specEdit(doc, m, std::move(after), "Delete paint");
}

}  // namespace ink
