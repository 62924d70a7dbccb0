#include "core/doc/model_step.hpp"

#include <algorithm>

namespace ink {

ModelHeader headerOf(const DocumentModel& m) {
  return {m.name, m.channels, m.parts, m.blend, m.groups, m.skeleton, m.emotionGroups};
}

std::optional<std::size_t> modelIndex(const std::vector<DocumentModel>& models, const std::string& id) {
  for (std::size_t i = 0; i < models.size(); ++i)
    if (models[i].id == id) return i;
  return std::nullopt;
}

std::optional<std::size_t> curveIndex(const Extreme& e, const std::string& curveId) {
  for (std::size_t i = 0; i < e.curves.size(); ++i)
    if (e.curves[i].id == curveId) return i;
  return std::nullopt;
}

namespace {

using namespace step;

DocumentModel* findModel(std::vector<DocumentModel>& models, const std::string& id) {
  auto i = modelIndex(models, id);
  return i ? &models[*i] : nullptr;
}

Extreme* findExtreme(std::vector<DocumentModel>& models, const std::string& model, const std::string& extreme) {
  DocumentModel* m = findModel(models, model);
  if (!m) return nullptr;
  auto i = m->extremeIndex(extreme);
  return i ? &m->extremes[*i] : nullptr;
}

Part* findPart(std::vector<DocumentModel>& models, const std::string& model, const std::string& part) {
  DocumentModel* m = findModel(models, model);
  if (!m) return nullptr;
  for (Part& p : m->parts)
    if (p.id == part) return &p;
  return nullptr;
}

template <class T>
bool insertAt(std::vector<T>& v, std::size_t index, T value) {
  if (index > v.size()) return false;
  v.insert(v.begin() + std::ptrdiff_t(index), std::move(value));
  return true;
}

template <class T>
bool eraseAt(std::vector<T>& v, std::size_t index) {
  if (index >= v.size()) return false;
  v.erase(v.begin() + std::ptrdiff_t(index));
  return true;
}

bool moveWithin(std::vector<Stroke>& v, std::size_t from, std::size_t to) {
  if (from >= v.size() || to >= v.size()) return false;
  Stroke s = std::move(v[from]);
  v.erase(v.begin() + std::ptrdiff_t(from));
  v.insert(v.begin() + std::ptrdiff_t(to), std::move(s));
  return true;
}

void setHeader(DocumentModel& m, const ModelHeader& h) {
  m.name = h.name;
  m.channels = h.channels;
  m.parts = h.parts;
  m.blend = h.blend;
  m.groups = h.groups;
  m.skeleton = h.skeleton;
  m.emotionGroups = h.emotionGroups;
}

// `forward` true: apply; false: revert.
struct Runner {
  std::vector<DocumentModel>& models;
  bool forward;

  bool operator()(const InsertCurve& s) const { return curve(s.model, s.extreme, s.index, &s.curve, forward); }
  bool operator()(const RemoveCurve& s) const { return curve(s.model, s.extreme, s.index, &s.curve, !forward); }
  bool operator()(const InsertHiddenCopy& s) const {
    Extreme* e = findExtreme(models, s.model, s.extreme);
    if (!e) return false;
    if (!forward) return s.index < e->curves.size() && e->curves[s.index].id == s.curveId && eraseAt(e->curves, s.index);
    Extreme* src = findExtreme(models, s.model, s.source);
    if (!src) return false;
    auto at = curveIndex(*src, s.curveId);
    if (!at) return false;
    Stroke copy = src->curves[*at];
    copy.visible = false;
    return insertAt(e->curves, s.index, std::move(copy));
  }
  bool operator()(const MoveCurve& s) const {
    Extreme* e = findExtreme(models, s.model, s.extreme);
    return e && (forward ? moveWithin(e->curves, s.from, s.to) : moveWithin(e->curves, s.to, s.from));
  }
  bool operator()(const SetVisible& s) const {
    Extreme* e = findExtreme(models, s.model, s.extreme);
    if (!e || s.index >= e->curves.size()) return false;
    e->curves[s.index].visible = forward ? s.after : s.before;
    return true;
  }
  bool operator()(const JoinPart& s) const { return member(s.model, s.part, s.curveId, s.index, forward); }
  bool operator()(const LeavePart& s) const { return member(s.model, s.part, s.curveId, s.index, !forward); }
  bool operator()(const SetHeader& s) const {
    DocumentModel* m = findModel(models, s.model);
    if (!m) return false;
    setHeader(*m, forward ? s.after : s.before);
    return true;
  }
  bool operator()(const SetTree& s) const {
    DocumentModel* m = findModel(models, s.model);
    if (!m) return false;
    m->tree = forward ? s.after : s.before;
    m->treeRole = forward ? s.roleAfter : s.roleBefore;
    return true;
  }
  bool operator()(const SetGas& s) const {
    DocumentModel* m = findModel(models, s.model);
    if (!m) return false;
    m->gas = forward ? s.after : s.before;
    return true;
  }
  bool operator()(const SetApprox& s) const {
    DocumentModel* m = findModel(models, s.model);
    if (!m) return false;
    m->approx = forward ? s.after : s.before;
    return true;
  }
  bool operator()(const SetCoords& s) const {
    Extreme* e = findExtreme(models, s.model, s.extreme);
    if (!e) return false;
    e->coords = forward ? s.after : s.before;
    return true;
  }
  bool operator()(const SetPartCoords& s) const {
    Extreme* e = findExtreme(models, s.model, s.extreme);
    if (!e) return false;
    e->partCoords = forward ? s.after : s.before;
    return true;
  }
  bool operator()(const InsertExtreme& s) const { return extreme(s.model, s.index, s.extreme, forward); }
  bool operator()(const RemoveExtreme& s) const { return extreme(s.model, s.index, s.extreme, !forward); }
  bool operator()(const InsertModel& s) const { return model(s.index, s.model, forward); }
  bool operator()(const RemoveModel& s) const { return model(s.index, s.model, !forward); }

  bool curve(const std::string& model, const std::string& extreme, std::size_t index,
             const Stroke* c, bool insert) const {
    Extreme* e = findExtreme(models, model, extreme);
    if (!e) return false;
    if (insert) return insertAt(e->curves, index, *c);
    return index < e->curves.size() && e->curves[index].id == c->id && eraseAt(e->curves, index);
  }
  bool member(const std::string& model, const std::string& part, const std::string& curveId,
              std::size_t index, bool insert) const {
    Part* p = findPart(models, model, part);
    if (!p) return false;
    if (insert) return insertAt(p->curveIds, index, curveId);
    return index < p->curveIds.size() && p->curveIds[index] == curveId && eraseAt(p->curveIds, index);
  }
  bool extreme(const std::string& model, std::size_t index, const Extreme& x, bool insert) const {
    DocumentModel* m = findModel(models, model);
    if (!m) return false;
    if (insert) return insertAt(m->extremes, index, x);
    return index < m->extremes.size() && m->extremes[index].id == x.id && eraseAt(m->extremes, index);
  }
  bool model(std::size_t index, const DocumentModel& x, bool insert) const {
    if (insert) return insertAt(models, index, x);
    return index < models.size() && models[index].id == x.id && eraseAt(models, index);
  }
};

std::size_t strokeBytes(const Stroke& s) {
  return s.id.capacity() + s.samples.capacity() * sizeof(Sample) +
         s.path.points.capacity() * sizeof(Vec2) +
         (s.path.widths.capacity() + s.path.alphas.capacity()) * sizeof(float);
}

std::size_t strokesBytes(const std::vector<Stroke>& v) {
  std::size_t n = v.capacity() * sizeof(Stroke);
  for (const Stroke& s : v) n += strokeBytes(s);
  return n;
}

std::size_t headerBytes(const ModelHeader& h) {
  std::size_t n = h.name.capacity() + h.channels.capacity() * sizeof(Channel) + h.parts.capacity() * sizeof(Part);
  for (const Part& p : h.parts) n += p.curveIds.capacity() * sizeof(std::string);
  n += h.groups.capacity() * sizeof(PointGroup);
  for (const PointGroup& g : h.groups) n += g.spans.capacity() * sizeof(GroupSpan);
  n += h.skeleton.bones.capacity() * sizeof(Bone) + h.skeleton.bindings.capacity() * sizeof(BoneBinding) +
       h.skeleton.overrides.capacity() * sizeof(OrderOverride);
  for (const BoneBinding& b : h.skeleton.bindings) n += b.weights.capacity() * sizeof(WeightKnot);
  n += h.emotionGroups.capacity() * sizeof(EmotionGroup);
  for (const EmotionGroup& g : h.emotionGroups) n += g.name.capacity() + g.members.capacity() * sizeof(EmotionDegree);
  return n;
}

std::size_t treeBytes(const TreeSpec& t) {
  return t.rules.capacity() + t.preset.capacity() + t.open.capacity() * sizeof(t.open[0]) +
         t.assignment.branchElement.capacity() * sizeof(std::uint32_t) +
         t.assignment.foliageElement.capacity() * sizeof(std::int32_t);
}

std::size_t gasBytes(const GasSpec& g) {
  std::size_t n = g.boundaryA.capacity() + g.boundaryB.capacity() + g.acceleration.capacity();
  for (const auto* list : {&g.components, &g.speedlines, &g.afterPhysics}) {
    n += list->capacity() * sizeof(std::string);
    for (const std::string& id : *list) n += id.capacity();
  }
  return n;
}

std::size_t approxBytes(const ApproxSpec& a) {
  std::size_t n = a.objects.capacity() * sizeof(ApproxObject) + a.poses.capacity() * sizeof(ApproxPose) +
                  a.paint.capacity() * sizeof(PaintStroke) + a.silhouettes.capacity() * sizeof(SilhouetteCurve);
  for (const ApproxObject& o : a.objects) n += strokeBytes(o.source);
  for (const ApproxPose& p : a.poses) n += p.objects.capacity() * sizeof(Transform3);
  for (const PaintStroke& p : a.paint) n += p.particles.capacity() * sizeof(SurfaceParticle);
  return n;
}

}  // namespace

bool applyStep(std::vector<DocumentModel>& models, const ModelStep& s) {
  return std::visit(Runner{models, true}, s);
}

bool revertStep(std::vector<DocumentModel>& models, const ModelStep& s) {
  return std::visit(Runner{models, false}, s);
}

bool applySteps(std::vector<DocumentModel>& models, const std::vector<ModelStep>& steps) {
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (applyStep(models, steps[i])) continue;
    while (i-- > 0) revertStep(models, steps[i]);
    return false;
  }
  return true;
}

void revertSteps(std::vector<DocumentModel>& models, const std::vector<ModelStep>& steps) {
  for (auto it = steps.rbegin(); it != steps.rend(); ++it) revertStep(models, *it);
}

std::size_t stepBytes(const ModelStep& s) {
  std::size_t n = sizeof(ModelStep);
  if (auto* c = std::get_if<InsertCurve>(&s)) n += strokeBytes(c->curve);
  if (auto* c = std::get_if<RemoveCurve>(&s)) n += strokeBytes(c->curve);
  if (auto* h = std::get_if<SetHeader>(&s)) n += headerBytes(h->before) + headerBytes(h->after);
  if (auto* c = std::get_if<SetCoords>(&s)) n += (c->before.capacity() + c->after.capacity()) * sizeof(double);
  if (auto* t = std::get_if<SetTree>(&s)) n += treeBytes(t->before) + treeBytes(t->after);
  if (auto* g = std::get_if<SetGas>(&s)) n += gasBytes(g->before) + gasBytes(g->after);
  if (auto* a = std::get_if<SetApprox>(&s)) n += approxBytes(a->before) + approxBytes(a->after);
  if (auto* x = std::get_if<InsertExtreme>(&s)) n += strokesBytes(x->extreme.curves);
  if (auto* x = std::get_if<RemoveExtreme>(&s)) n += strokesBytes(x->extreme.curves);
  if (auto* m = std::get_if<InsertModel>(&s))
    for (const Extreme& e : m->model.extremes) n += strokesBytes(e.curves);
  if (auto* m = std::get_if<RemoveModel>(&s))
    for (const Extreme& e : m->model.extremes) n += strokesBytes(e.curves);
  return n;
}

}  // namespace ink
