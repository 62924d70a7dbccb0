// The Editor's level 3 commands: the point pick, its numeric transform, named groups with
// their hierarchy, and the deformation settings. Group lists are the sketch layer's
// (Document::groups, an Edit's groups snapshot) or the target model's (DocumentModel::groups, a
// SetHeader step), so every change is one undo step.
#include <algorithm>
#include <cmath>

#include "core/anim/track_property.hpp"
#include "core/doc/name_limit.hpp"
#include "core/editor/editor_state.hpp"
#include "core/commands/group_edits.hpp"
#include "core/editor/moving_points.hpp"
#include "core/group/group_limits.hpp"
#include "core/group/group_property.hpp"
#include "core/stroke/stroke_limits.hpp"

namespace ink {

namespace {

/// Inside the ranges of a drawing (core/stroke/stroke_limits.hpp), so a transformed drawing
/// saves as it is shown rather than clamped.
bool withinFile(Vec2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.x) <= kPositionLimit && std::abs(p.y) <= kPositionLimit;
}
bool withinFile(const StrokePath& path) {
  for (Vec2 p : path.points)
    if (!withinFile(p)) return false;
  for (float w : path.widths)
    if (!(w >= 0 && w <= kMaxStrokeWidth)) return false;
  return true;
}

/// The plan that replaces the target's group list by `after`.
EditPlan groupsPlan(const Document& doc, const DrawingRef& target, std::vector<PointGroup> after,
                    std::string label) {
  const std::vector<PointGroup>* before = groupsOf(doc, target);
  if (!before) return refuse("the target has no groups");
  if (target.isSketch()) {
    PlannedEdit p;
    p.edit.label = std::move(label);
    p.edit.nextIdBefore = p.edit.nextIdAfter = doc.nextId;
    p.edit.groupsBefore = *before;
    p.edit.groupsAfter = std::move(after);
    return p;
  }
  const DocumentModel* m = nullptr;
  for (const DocumentModel& x : doc.models)
    if (x.id == target.modelId) m = &x;
  ModelHeader h = headerOf(*m), changed = h;
  changed.groups = std::move(after);
  return fromSteps(doc, ModelSteps{step::SetHeader{m->id, std::move(h), std::move(changed)}}, std::move(label));
}

/// A model group's angles go with it, in the same edit: its "group:<id>" tracks and the
/// instances' values of it (as a removed channel's). The sketch layer's groups have neither.
void dropGroupAngles(const Document& doc, const std::string& modelId, const std::string& groupId, PlannedEdit& p) {
  Scene scene = doc.scene;
  std::vector<std::string> instances;
  for (Instance& in : scene.instances) {
    if (in.modelId != modelId) continue;
    instances.push_back(in.id);
    eraseInstanceValue(in, groupProperty(groupId));
  }
  Timeline tl = doc.timeline;
  std::erase_if(tl.tracks, [&](const Track& t) {
    return t.target.property == groupProperty(groupId) &&
           std::find(instances.begin(), instances.end(), t.target.object) != instances.end();
  });
  if (!(scene == doc.scene)) p.edit.sceneBefore = doc.scene, p.edit.sceneAfter = std::move(scene);
  if (!(tl == doc.timeline)) p.edit.timelineBefore = doc.timeline, p.edit.timelineAfter = std::move(tl);
}

const char* kNoPick = "nothing is picked: pick control points with the Group tool first";

}  // namespace

void Editor::setPickShape(PickShape shape) { s_->ctx.pickShape = shape; }
PickShape Editor::pickShape() const { return s_->ctx.pickShape; }
const PointPick& Editor::pointPick() const { return s_->ctx.pick(); }
std::size_t Editor::pickedPointCount() const { return pointCount(s_->ctx.pick()); }
void Editor::setPointPick(PointPick pick) {
  s_->cancelGesture();
  s_->ctx.setPick(std::move(pick));
}
void Editor::clearPointPick() { setPointPick({}); }

Result<> Editor::transformPoints(double dx, double dy, double rotateDeg, double scaleX, double scaleY) {
  State& s = *s_;
  for (double v : {dx, dy, rotateDeg, scaleX, scaleY})
    if (!std::isfinite(v)) return refuse("the transform needs finite numbers");
  if (scaleX == 0 || scaleY == 0) return refuse("a scale of 0 would flatten the points");
  return s.onDrawing([&]() -> Result<> {
    EditContext& c = s.ctx;
    if (c.pick().empty()) return refuse(kNoPick);
    // The identity moves nothing, and about a pivot it would round points by an ulp: no edit.
    if (dx == 0 && dy == 0 && rotateDeg == 0 && scaleX == 1 && scaleY == 1) return {};
    Vec2 p = pointPivot();
    Affine m = Affine::aboutPivot(p, {dx, dy}, rotateDeg, scaleX, scaleY);
    std::vector<std::size_t> indices;
    std::vector<Stroke> moved;
    bool changed = false;
    for (const PickedCurve& pc : capturePick(c.drawing(), movingPick(c))) {
      indices.push_back(pc.index);
      moved.push_back(movedPoints(pc, m));
      if (!withinFile(moved.back().path))
        return refuse("the transform would move points beyond 1e9 px or widths beyond 10,000 px");
      changed = changed || moved.back().path != pc.original.path;
    }
    std::optional<std::vector<PointGroup>> anchors = carriedAnchors(c, m);
    if (anchors)
      for (const PointGroup& g : *anchors)
        if (!withinFile(g.anchor)) return refuse("the transform would move a group's anchor beyond 1e9 px");
    if (!changed) return {};  // nothing moved: no empty undo step
    Edit e = replaceStrokesEdit(c.doc, c.target, indices, std::move(moved), "Transform points");
    if (anchors) {
      e.groupsBefore = c.doc.groups;
      e.groupsAfter = std::move(*anchors);
    }
    c.commit(std::move(e));
    c.pointPivot = m(p);
    return {};
  });
}

Vec2 Editor::pointPivot() const {
  s_->ctx.pick();
  if (auto f = pickFrame(s_->ctx)) return f->pivot;
  return s_->ctx.pointPivot.value_or(Vec2(0));
}
void Editor::setPointPivot(Vec2 p) {
  s_->ctx.pick();
  if (std::isfinite(p.x) && std::isfinite(p.y)) s_->ctx.pointPivot = p;
}

const std::vector<PointGroup>& Editor::groups() const {
  const std::vector<PointGroup>* g = groupsOf(s_->ctx.doc, s_->ctx.target);
  return g ? *g : s_->ctx.doc.groups;
}

Result<std::string> Editor::saveGroup(std::string name, bool exclusive) {
  State& s = *s_;
  EditContext& c = s.ctx;
  if (name.empty()) return refuse("a group needs a name");
  if (name.size() > kMaxNameBytes) return refuse(nameTooLongMessage("a group"));
  if (c.pick().empty()) return refuse(kNoPick);
  PointGroup g;
  g.id = "g" + std::to_string(c.doc.nextId);
  g.name = std::move(name);
  g.spans = spansOf(c.drawing(), c.pick());
  g.anchor = pointPivot();
  std::vector<PointGroup> after = groups();
  if (exclusive) takeOutPoints(after, c.drawing(), c.pick(), g.id);
  after.push_back(g);
  EditPlan p = groupsPlan(c.doc, c.target, std::move(after), "Save group");
  if (!p) return p.refusal();
  p.value().edit.nextIdAfter = c.doc.nextId + 1;
  p.value().id = g.id;
  std::optional<Vec2> pivot = c.pointPivot;
  Result<std::string> r = s.commitPlan(std::move(p));
  if (r.ok()) {
    c.restoredGroup = r.value();
    c.pointPivot = pivot;
  }
  return r;
}

Result<std::string> Editor::restoreGroup(const std::string& groupId) {
  State& s = *s_;
  const std::vector<PointGroup>& list = groups();
  auto i = groupIndex(list, groupId);
  if (!i) return refuse("no group " + groupId + " here");
  PointPick pick = validPick(s.ctx.drawing(), pickOf(s.ctx.drawing(), list[*i].spans));
  if (pick.empty()) return refuse("none of the points of '" + list[*i].name + "' is in this drawing");
  Vec2 anchor = list[*i].anchor;
  setPointPick(std::move(pick));
  s.ctx.restoredGroup = groupId;
  s.ctx.pointPivot = anchor;
  s.ctx.toolMessage.clear();
  return groupId;
}

const std::string& Editor::restoredGroup() const {
  s_->ctx.pick();  // forgets it if the target changed
  return s_->ctx.restoredGroup;
}

Result<> Editor::renameGroup(const std::string& groupId, std::string name) {
  if (name.empty()) return refuse("a group needs a name");
  if (name.size() > kMaxNameBytes) return refuse(nameTooLongMessage("a group"));
  std::vector<PointGroup> after = groups();
  auto i = groupIndex(after, groupId);
  if (!i) return refuse("no group " + groupId + " here");
  after[*i].name = std::move(name);
  return s_->commitPlan(groupsPlan(s_->ctx.doc, s_->ctx.target, std::move(after), "Rename group")).withoutValue();
}

Result<> Editor::deleteGroup(const std::string& groupId) {
  std::vector<PointGroup> after = groups();
  if (!groupIndex(after, groupId)) return refuse("no group " + groupId + " here");
  const std::string id = groupId;  // the caller's string may live in the document
  removeGroup(after, id);
  const Document& doc = s_->ctx.doc;
  EditPlan p = groupsPlan(doc, s_->ctx.target, std::move(after), "Delete group");
  if (p && !s_->ctx.target.isSketch()) dropGroupAngles(doc, s_->ctx.target.modelId, id, p.value());
  Result<std::string> r = s_->commitPlan(std::move(p));
  if (r.ok() && s_->ctx.restoredGroup == id) s_->ctx.restoredGroup.clear();
  return r.withoutValue();
}

Result<> Editor::setGroupParent(const std::string& childId, const std::string& parentId) {
  std::vector<PointGroup> after = groups();
  auto child = groupIndex(after, childId);
  if (!child) return refuse("no group " + childId + " here");
  auto parent = groupIndex(after, parentId);
  if (!parentId.empty() && !parent) return refuse("no group " + parentId + " here");
  if (childId == parentId) return refuse("a group cannot hang from itself");
  if (wouldCycle(after, childId, parentId))
    return refuse("'" + after[*child].name + "' cannot hang from '" + after[*parent].name +
                   "': that group already hangs from it (a hierarchy has no loops)");
  if (after[*child].parentId == parentId) return {};
  after[*child].parentId = parentId;
  return s_->commitPlan(groupsPlan(s_->ctx.doc, s_->ctx.target, std::move(after), "Link group")).withoutValue();
}

Result<> Editor::setGroupAnchor(const std::string& groupId, Vec2 anchor) {
  if (!std::isfinite(anchor.x) || !std::isfinite(anchor.y)) return refuse("the anchor needs finite coordinates");
  std::vector<PointGroup> after = groups();
  auto i = groupIndex(after, groupId);
  if (!i) return refuse("no group " + groupId + " here");
  after[*i].anchor = anchor;
  Result<std::string> r = s_->commitPlan(groupsPlan(s_->ctx.doc, s_->ctx.target, std::move(after), "Group anchor"));
  if (r.ok() && restoredGroup() == groupId) s_->ctx.pointPivot = anchor;
  return r.withoutValue();
}

Result<> Editor::setGroupLimits(const std::string& groupId, const GroupLimits& limits) {
  if (std::string why = groupLimitsProblem(limits); !why.empty()) return refuse(std::move(why));
  std::vector<PointGroup> after = groups();
  auto i = groupIndex(after, groupId);
  if (!i) return refuse("no group " + groupId + " here");
  if (after[*i].limits == limits) return {};
  after[*i].limits = limits;
  return s_->commitPlan(groupsPlan(s_->ctx.doc, s_->ctx.target, std::move(after), "Joint limits")).withoutValue();
}

const DeformSettings& Editor::deformSettings() const { return s_->ctx.doc.deform; }

Result<> Editor::setDeformSettings(const DeformSettings& v) {
  if (std::string why = deformSettingsProblem(v); !why.empty()) return refuse(std::move(why));
  const Document& doc = s_->ctx.doc;
  if (v == doc.deform) return {};
  PlannedEdit p;
  p.edit.label = "Deformation settings";
  p.edit.nextIdBefore = p.edit.nextIdAfter = doc.nextId;
  p.edit.deformBefore = doc.deform;
  p.edit.deformAfter = v;
  return s_->commitPlan(std::move(p)).withoutValue();
}

bool Editor::deformSourceReady() const { return s_->deform.sourceReady(s_->ctx); }
void Editor::clearDeformSource() { s_->deform.clearSource(); }
const std::string& Editor::lastToolMessage() const { return s_->ctx.toolMessage; }

}  // namespace ink
