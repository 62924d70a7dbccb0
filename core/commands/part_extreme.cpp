#include "core/commands/part_extreme.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/commands/pose_view.hpp"
#include "core/model/channel_values.hpp"
#include "core/commands/extreme_ops.hpp"

namespace ink {

namespace {

/// The coords `e` holds the part at: its partCoords entry, or (a whole-model extreme) its
/// own coords; null when the extreme was drawn for other parts only.
const std::vector<double>* coordsFor(const Extreme& e, const std::string& partId) {
  if (e.partCoords.empty()) return &e.coords;
  for (const PartCoords& pc : e.partCoords)
    if (pc.partId == partId) return &pc.coords;
  return nullptr;
}

double gap(const std::vector<Channel>& channels, const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
    double d = std::abs(a[k] - b[k]);
    if (k < channels.size() && channels[k].periodic()) {
      d = std::fmod(d, 360);  // 370 degrees apart is 10
      d = std::min(d, 360 - d);
    }
    sum += d * d;
  }
  return std::sqrt(sum);
}

/// On the file's grid, as the reader compares part coords (yaw wrapped).
bool samePlace(const std::vector<Channel>& channels, const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == channels.size() && sameChannelCoords(channels, a, b);
}

void translate(Stroke& s, Vec2 by) {
  for (Vec2& q : s.path.points) q += by;
  for (Sample& x : s.samples) x.x += by.x, x.y += by.y;
}

/// The part's curves of `e` (a copy of its nearest extreme) made into the drawing the part shows
/// now: its in-between at the new coords, moved from where that in-between has the bone's rest
/// head to the rest head's (x, y) (an extreme drawn for a part is drawn in place). Pen samples
/// follow a curve whose shape is the copied one's; an in-between shape drops them. Curves
/// hidden at those coords keep their copied shape, in place.
void drawInPlace(Extreme& e, const std::vector<std::string>& curveIds, const PartView& view, Vec2 restHead) {
  const Vec2 shift = restHead - view.drawnHead;
  for (Stroke& s : e.curves) {
    if (std::find(curveIds.begin(), curveIds.end(), s.id) == curveIds.end()) continue;
    auto shown = std::find_if(view.drawing.begin(), view.drawing.end(), [&](const Stroke& d) { return d.id == s.id; });
    if (shown != view.drawing.end() && shown->path.points != s.path.points) {
      s.path = shown->path;
      s.samples.clear();
    } else if (shown != view.drawing.end()) {
      s.path = shown->path;
    }
    translate(s, shift);
  }
}

}  // namespace

EditPlan planCreatePartExtreme(const Document& doc, const std::string& instanceId, const std::string& partId,
                               double frame) {
  auto posed = posedInstanceAt(doc, instanceId, frame);
  if (!posed) return refuse("no instance " + instanceId + " with a model");
  const DocumentModel& m = *posed->model;
  bool bound = false;
  for (const BoneBinding& b : m.skeleton.bindings) bound = bound || b.partId == partId;
  if (!bound) return refuse("part " + partId + " is not bound to a bone");
  RiggedModel rig;
  rig.build(m, m.skeleton);
  std::vector<PartView> views;
  rig.partViews(posed->instance, posed->camera, views);
  const PartView* view = nullptr;
  for (const PartView& v : views)
    if (v.partId == partId) view = &v;
  if (!view) return refuse("part " + partId + " is not in view at this frame");
  // The coords the saved file will hold, so clashes are found as the reader finds them.
  std::vector<double> coords = view->coords;
  if (std::string why = normaliseCoords(m, coords); !why.empty())
    return refuse("part " + partId + " is seen where its model's channels do not reach: " + why);
  // The part's own extremes when it has any, else the whole-model ones it is drawn from.
  bool ownExtremes = false;
  for (const Extreme& e : m.extremes)
    for (const PartCoords& pc : e.partCoords) ownExtremes = ownExtremes || pc.partId == partId;
  const Extreme* nearest = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const Extreme& e : m.extremes) {
    const std::vector<double>* c = coordsFor(e, partId);
    if (!c || (ownExtremes && e.partCoords.empty())) continue;
    if (samePlace(m.channels, *c, coords)) return refuse("the part already has an extreme there");
    if (double g = gap(m.channels, *c, coords); g < best) best = g, nearest = &e;
  }
  if (!nearest) return refuse("the model has no extreme to start the part's drawing from");
  Document ids;
  ids.nextId = doc.nextId;
  Extreme e = *nearest;
  const std::vector<BoneFrame> rest = restFrames(m.skeleton);
  const std::size_t bone = m.skeleton.boneIndex(view->boneId);
  if (bone >= rest.size()) return refuse("part " + partId + " is bound to a missing bone");
  const glm::dvec3 head = rest[bone].head;
  for (const Part& part : m.parts)
    if (part.id == partId) drawInPlace(e, part.curveIds, *view, {head.x, head.y});
  e.id = ids.newId('e');
  e.coords = coords;
  e.partCoords = {PartCoords{partId, coords}};
  e.generated.reset();  // drawn by the animator, whatever it was copied from
  std::string id = e.id;
  PlannedEdit p{modelEdit(doc, {step::InsertExtreme{m.id, m.extremes.size(), std::move(e)}}, "New part extreme"), id};
  p.edit.nextIdAfter = ids.nextId;
  return p;
}

}  // namespace ink
