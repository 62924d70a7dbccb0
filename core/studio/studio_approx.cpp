// The studio's approximate 3D models (docs/approximate-3d.md, "In the studio"; dissertation
// 5.3): the pen's object and paint modes, what the 3D section shows of a model, and its edits,
// each planned in core/commands/approx_edits and committed as one undo step on the model whose
// extreme is edited.
#include <algorithm>
#include <cmath>

#include "core/approx/object_pose.hpp"
#include "core/approx/posed_objects.hpp"
#include "core/editor/pointer_event.hpp"
#include "core/commands/approx_edits.hpp"
#include "core/commands/extreme_ops.hpp"
#include "core/studio/studio.hpp"

namespace ink {

namespace {

std::vector<double> nineOf(const Transform3& t) {
  return {t.translate.x, t.translate.y, t.translate.z, t.rotate.x, t.rotate.y,
          t.rotate.z,    t.scale.x,     t.scale.y,     t.scale.z};
}

Result<Transform3> transformOf(const std::vector<double>& v) {
  if (v.size() != 9) return refuse("a transform is nine numbers: translate x, y, z, rotate yaw, pitch, roll, scale x, y, z");
  for (double x : v)
    if (!std::isfinite(x)) return refuse("a transform's numbers must be finite");
  Transform3 t;
  t.translate = {v[0], v[1], v[2]};
  t.rotate = {v[3], v[4], v[5]};
  t.scale = {v[6], v[7], v[8]};
  return t;
}

}  // namespace

Result<std::pair<const DocumentModel*, std::string>> Studio::approxTarget() const {
  if (playhead_.cameraView()) return refuse("the camera view shows the animation: edit an extreme of the model");
  const DrawingRef& t = editor_.target();
  const DocumentModel* m = t.modelId.empty() ? nullptr : model(t.modelId);
  if (!m || editor_.onInbetween() || !m->extremeIndex(t.extremeId))
    return refuse("3D objects live in a model's extremes: edit one (select a model, move its sliders onto an extreme)");
  return std::pair{m, t.extremeId};
}

Result<> Studio::setApproxMode(std::string_view mode) {
  if (mode != "draw" && mode != "object" && mode != "paint" && mode != "transform")
    return refuse("no 3D mode \"" + std::string(mode) + "\" (the modes: draw, object, paint, transform)");
  approxMode_ = std::string(mode);
  gizmoDrag_.reset();
  editor_.setCaptureStrokes(mode == "object" || mode == "paint");
  if (mode != "draw") (void)setTool("pen");
  touch();
  return {};
}

Result<> Studio::selectApproxObject(const std::string& objectId) {
  if (!objectId.empty()) {
    Result<std::pair<const DocumentModel*, std::string>> t = approxTarget();
    const DocumentModel* m = t ? t.value().first : model(selected_);
    const bool found = m && std::any_of(m->approx.objects.begin(), m->approx.objects.end(),
                                        [&](const ApproxObject& o) { return o.id == objectId; });
    if (!found) return refuse("no object " + objectId + " in the model edited");
  }
  approxObject_ = objectId;
  touch();
  return {};
}

Result<> Studio::setPaintPrimitive(const std::string& curveId) {
  if (!curveId.empty()) {
    Result<std::pair<const DocumentModel*, std::string>> t = approxTarget();
    if (!t) return t.refusal();
    const Extreme& e = t.value().first->extremes[*t.value().first->extremeIndex(t.value().second)];
    if (!curveIndex(e, curveId)) return refuse("no curve " + curveId + " in the extreme edited");
  }
  paintPrimitive_ = curveId;
  touch();
  return {};
}

void Studio::setShowSilhouettes(bool on) {
  showSilhouettes_ = on;
  touch();
}

Result<ApproxInfo> Studio::approxInfo(const std::string& modelId) const {
  const DocumentModel* m = model(modelId.empty() ? selected_ : modelId);
  if (!m) return refuse(modelId.empty() ? "no model selected" : "no model " + modelId);
  ApproxInfo info;
  info.modelId = m->id;
  info.name = m->name;
  info.mode = approxMode_;
  info.primitive = paintPrimitive_;
  info.showSilhouettes = showSilhouettes_;
  const DrawingRef& t = editor_.target();
  if (t.modelId == m->id && !editor_.onInbetween() && m->extremeIndex(t.extremeId)) info.extreme = t.extremeId;
  const ApproxSpec& spec = m->approx;
  const ApproxPose pose = poseShown(spec, info.extreme);
  info.posed = !info.extreme.empty() && spec.poseOf(info.extreme);
  info.modelTransform = nineOf(pose.model);
  info.pivot = {spec.pivot.x, spec.pivot.y, spec.pivot.z};
  const std::vector<ApproxMesh>& meshes = approxView_.meshes(spec);
  for (std::size_t i = 0; i < spec.objects.size(); ++i) {
    const ApproxObject& o = spec.objects[i];
    ApproxObjectInfo oi;
    oi.id = o.id;
    oi.name = o.name;
    oi.shape = std::string(toName(o.shape));
    oi.depth = o.depth;
    if (i < meshes.size()) {
      oi.triangles = int(meshes[i].triangles.size());
      oi.ellipsoid = meshes[i].ellipsoid;
    }
    if (oi.triangles == 0) oi.problem = "its outline does not make an object: draw it again";
    oi.transform = nineOf(i < pose.objects.size() ? pose.objects[i] : Transform3{});
    info.objects.push_back(std::move(oi));
  }
  if (std::none_of(spec.objects.begin(), spec.objects.end(), [&](const ApproxObject& o) { return o.id == approxObject_; }))
    info.selectedObject.clear();
  else
    info.selectedObject = approxObject_;
  for (const PaintStroke& p : spec.paint) {
    info.paint.push_back({p.id, p.primitive, int(p.particles.size())});
    info.particles += int(p.particles.size());
  }
  info.silhouetteCurves = int(spec.silhouettes.size());
  return info;
}

Result<> Studio::finishApproxStroke(Stroke stroke) {
  Result<std::pair<const DocumentModel*, std::string>> t = approxTarget();
  if (!t) return t.refusal();
  const auto [m, extremeId] = t.value();
  stroke.id.clear();
  if (approxMode_ == "paint") {
    // The primitive chosen for paint, if it is still a curve of the model (else on top).
    std::string primitive = paintPrimitive_;
    const Extreme& e = m->extremes[*m->extremeIndex(extremeId)];
    if (!primitive.empty() && !curveIndex(e, primitive)) primitive.clear();
    return done(editor_.commitEdit(planPaintOnObjects(document(), m->id, extremeId, std::move(stroke), primitive,
                                                       approxView_.meshes(m->approx))))
        .withoutValue();
  }
  const bool redraw = std::any_of(m->approx.objects.begin(), m->approx.objects.end(),
                                  [&](const ApproxObject& o) { return o.id == approxObject_; });
  if (redraw)
    return done(editor_.commitEdit(planRedrawApproxObject(document(), m->id, approxObject_, std::move(stroke),
                                                          approxView_.meshes(m->approx), extremeId)))
        .withoutValue();
  Result<std::string> made = done(editor_.commitEdit(planNewApproxObject(document(), m->id, extremeId, std::move(stroke))));
  if (!made) return made.refusal();
  approxObject_ = made.value();
  return {};
}

Result<> Studio::setApproxObjectName(const std::string& objectId, const std::string& name) {
  Result<std::pair<const DocumentModel*, std::string>> t = approxTarget();
  const DocumentModel* m = t ? t.value().first : model(selected_);
  if (!m) return refuse("no model selected");
  ApproxObjectChange c;
  c.name = name;
  return done(editor_.commitEdit(planSetApproxObject(document(), m->id, objectId, c, approxView_.meshes(m->approx))))
      .withoutValue();
}

Result<> Studio::setApproxObjectShape(const std::string& objectId, std::string_view shape) {
  const DocumentModel* m = model(editor_.target().modelId.empty() ? selected_ : editor_.target().modelId);
  if (!m) return refuse("no model selected");
  std::optional<ApproxShape> s = approxShapeNamed(shape);
  if (!s) return refuse("no shape \"" + std::string(shape) + "\" (the shapes: auto, ellipsoid, inflated)");
  ApproxObjectChange c;
  c.shape = *s;
  return done(editor_.commitEdit(planSetApproxObject(document(), m->id, objectId, c, approxView_.meshes(m->approx))))
      .withoutValue();
}

Result<> Studio::setApproxObjectDepth(const std::string& objectId, double depth) {
  const DocumentModel* m = model(editor_.target().modelId.empty() ? selected_ : editor_.target().modelId);
  if (!m) return refuse("no model selected");
  ApproxObjectChange c;
  c.depth = depth;
  return done(editor_.commitEdit(planSetApproxObject(document(), m->id, objectId, c, approxView_.meshes(m->approx))))
      .withoutValue();
}

Result<> Studio::setApproxTransform(const std::string& objectId, const std::vector<double>& nine) {
  Result<std::pair<const DocumentModel*, std::string>> t = approxTarget();
  if (!t) return t.refusal();
  Result<Transform3> tr = transformOf(nine);
  if (!tr) return tr.refusal();
  return done(editor_.commitEdit(planSetApproxTransform(document(), t.value().first->id, t.value().second, objectId, tr.value())))
      .withoutValue();
}

Result<> Studio::deleteApproxObject(const std::string& objectId) {
  const DocumentModel* m = model(editor_.target().modelId.empty() ? selected_ : editor_.target().modelId);
  if (!m) return refuse("no model selected");
  Result<> r = done(editor_.commitEdit(planDeleteApproxObject(document(), m->id, objectId))).withoutValue();
  if (r && approxObject_ == objectId) approxObject_.clear();
  return r;
}

Result<> Studio::copySilhouettes() {
  Result<std::pair<const DocumentModel*, std::string>> t = approxTarget();
  if (!t) return t.refusal();
  const DocumentModel* m = t.value().first;
  return done(editor_.commitEdit(planCopySilhouettes(document(), m->id, t.value().second, approxView_.meshes(m->approx))))
      .withoutValue();
}

Result<std::string> Studio::newExtremeFromPose() {
  const DocumentModel* m = model(selected_);
  if (!m) return refuse("no model selected");
  if (playhead_.cameraView()) return refuse("the camera view shows the animation: select the model's extremes first");
  // From the extreme edited; on an in-between (the sliders moved to the new view) the nearest.
  const std::vector<double> coords = sliders_.valuesOf(*m);
  std::string from;
  if (const DrawingRef& t = editor_.target(); t.modelId == m->id && !editor_.onInbetween() && m->extremeIndex(t.extremeId))
    from = t.extremeId;
  else if (auto n = nearestExtreme(*m, coords))
    from = m->extremes[*n].id;
  if (from.empty()) return refuse("the model has no extreme to copy");
  if (m->extremes[*m->extremeIndex(from)].coords == coords)
    return refuse("move the sliders to the view of the new extreme first (an extreme already sits here)");
  Result<std::string> made = done(editor_.commitEdit(planNewExtremeFromPose(document(), m->id, from, coords)));
  if (made) (void)editExtreme(made.value());
  return made;
}

Result<> Studio::deletePaintStroke(const std::string& paintId) {
  const DocumentModel* m = model(editor_.target().modelId.empty() ? selected_ : editor_.target().modelId);
  if (!m) return refuse("no model selected");
  return done(editor_.commitEdit(planDeletePaintStroke(document(), m->id, paintId))).withoutValue();
}

std::optional<ApproxGizmo> Studio::gizmo() const {
  Result<std::pair<const DocumentModel*, std::string>> t = approxTarget();
  if (!t || t.value().first->approx.empty()) return std::nullopt;
  const ApproxSpec& spec = t.value().first->approx;
  const std::vector<ApproxMesh>& meshes = approxView_.meshes(spec);
  const std::vector<PosedObject> posed = posedObjects(spec, meshes, t.value().second);
  // The ring rounds what it turns: the object's outline (or every object's) as the extreme shows it.
  auto reach = [&](std::size_t i, glm::dvec2 about) {
    double r = 0;
    for (const glm::vec3& v : meshes[i].vertices) {
      const glm::dvec3 q = posed[i].place.point(glm::dvec3(v));
      r = std::max(r, glm::length(glm::dvec2(q.x, q.y) - about));
    }
    return r;
  };
  ApproxGizmo g;
  const auto i = std::find_if(spec.objects.begin(), spec.objects.end(), [&](const ApproxObject& o) { return o.id == approxObject_; });
  if (i != spec.objects.end()) {
    const std::size_t k = std::size_t(i - spec.objects.begin());
    if (k >= posed.size()) return std::nullopt;
    const glm::dvec3 c = posed[k].place.point(glm::dvec3(meshes[k].centre));
    g.centre = {c.x, c.y};
    g.radius = reach(k, g.centre);
  } else {
    const ApproxPose pose = poseShown(spec, t.value().second);
    g.centre = {spec.pivot.x + pose.model.translate.x, spec.pivot.y + pose.model.translate.y};
    g.radius = 0;
    for (std::size_t k = 0; k < posed.size(); ++k) g.radius = std::max(g.radius, reach(k, g.centre));
  }
  g.radius = std::max(g.radius, 24 / std::max(editor_.view().zoom, 1e-9));  // a ring one can take
  return g;
}

Result<> Studio::gizmoPointer(const double* records, std::size_t count) {
  Result<> out;
  for (std::size_t k = 0; k < count; ++k) {
    const PointerEvent e = decodePointer(records + k * pointer_record::kSize, editor_.view());
    if (e.phase == pointer_record::Cancel) {
      gizmoDrag_.reset();
      continue;
    }
    if (!e.positionOk) continue;
    if (e.phase == pointer_record::Down) {
      gizmoDrag_.reset();
      std::optional<ApproxGizmo> g = gizmo();
      if (!g) {
        out = refuse("the gizmo moves 3D objects: edit an extreme of a model that has some");
        continue;
      }
      const GizmoPart part = g->hit(e.scene, 1 / std::max(editor_.view().zoom, 1e-9), e.plainStroke);
      if (part == GizmoPart::None) {
        out = refuse("take the gizmo by its centre (move), its ring (turn; Alt: in depth) or its corner (scale)");
        continue;
      }
      const auto [m, extremeId] = approxTarget().value();
      const ApproxPose pose = poseShown(m->approx, extremeId);
      GizmoDrag d;
      d.part = part;
      d.from = d.to = e.scene;
      d.at = *g;
      const auto i = std::find_if(m->approx.objects.begin(), m->approx.objects.end(),
                                  [&](const ApproxObject& o) { return o.id == approxObject_; });
      if (i != m->approx.objects.end()) {
        const std::size_t idx = std::size_t(i - m->approx.objects.begin());
        d.objectId = approxObject_;
        d.start = pose.objects[idx];
        ApproxPose still = pose;  // the object at rest in the model: its translate moves by the model's map
        still.objects[idx] = Transform3{};
        d.viewOfTranslate = objectToView(still, idx, glm::dvec3(approxView_.meshes(m->approx)[idx].centre), m->approx.pivot).linear;
      } else {
        d.start = pose.model;
      }
      gizmoDrag_ = d;
      continue;
    }
    if (!gizmoDrag_) continue;
    gizmoDrag_->to = e.scene;
    if (e.phase != pointer_record::Up) continue;
    const GizmoDrag d = *gizmoDrag_;
    gizmoDrag_.reset();
    if (d.to == d.from) continue;
    const Transform3 t = draggedTransform(d.start, d.part, d.at.centre, d.from, d.to, d.viewOfTranslate);
    Result<std::pair<const DocumentModel*, std::string>> target = approxTarget();
    if (!target) {
      out = target.refusal();
      continue;
    }
    Result<> r = done(editor_.commitEdit(
                          planSetApproxTransform(document(), target.value().first->id, target.value().second, d.objectId, t)))
                     .withoutValue();
    if (!r) out = r;
  }
  touch();
  return out;
}

}  // namespace ink
