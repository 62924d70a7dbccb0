// The studio's level 3 calls: the Group tool's point pick and its numeric transform, named
// groups and their hierarchy (turned per instance on the timeline), the Deform tool's settings.
// The editor checks and makes every edit; the studio refuses what the paper cannot mean (an
// in-between or the camera's picture has no points to pick).
#include <cmath>

#include "core/group/group_property.hpp"
#include "core/studio/studio.hpp"
#include "core/studio/studio_checks.hpp"
#include "core/studio/studio_names.hpp"

namespace ink {

Result<> Studio::setPickShape(std::string_view shape) {
  Result<PickShape> s = kPickShapeNames.parse(shape);
  if (!s) return s.refusal();
  editor_.setPickShape(s.value());
  touch();
  return {};
}

void Studio::clearPointPick() {
  editor_.clearPointPick();
  touch();
}

Result<> Studio::transformPoints(double dx, double dy, double rotateDeg, double scaleX, double scaleY) {
  if (!canDraw()) return refuse(kNoDrawingHere);
  return done(editor_.transformPoints(dx, dy, rotateDeg, scaleX, scaleY));
}

Result<> Studio::setPointPivot(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return refuse("the pivot needs finite numbers");
  if (editor_.pointPick().empty()) return refuse("nothing is picked: pick control points with the Group tool first");
  editor_.setPointPivot({x, y});
  touch();
  return {};
}

Result<std::vector<PointGroup>> Studio::modelGroups(const std::string& modelId) const {
  if (modelId.empty()) return document().groups;
  const DocumentModel* m = model(modelId);
  if (!m) return refuse("no model " + modelId);
  return m->groups;
}

Result<std::string> Studio::saveGroup(const std::string& name, bool exclusive) {
  if (!canDraw()) return refuse(kNoDrawingHere);
  return done(editor_.saveGroup(name, exclusive));
}

Result<> Studio::restoreGroup(const std::string& groupId) {
  if (!canDraw()) return refuse(kNoDrawingHere);
  return done(editor_.restoreGroup(groupId).withoutValue());
}

Result<> Studio::renameGroup(const std::string& groupId, const std::string& name) {
  return done(editor_.renameGroup(groupId, name));
}

Result<> Studio::deleteGroup(const std::string& groupId) { return done(editor_.deleteGroup(groupId)); }

Result<> Studio::setGroupParent(const std::string& childId, const std::string& parentId) {
  return done(editor_.setGroupParent(childId, parentId));
}

Result<> Studio::setGroupAnchor(const std::string& groupId, double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return refuse("the anchor needs finite numbers");
  return done(editor_.setGroupAnchor(groupId, {x, y}));
}

Result<> Studio::setGroupLimits(const std::string& groupId, bool on, double minDegrees, double maxDegrees) {
  return done(editor_.setGroupLimits(groupId, GroupLimits{on, minDegrees, maxDegrees}));
}

Result<> Studio::reachWithGroups(const std::string& instanceId, double fromX, double fromY, double toX, double toY) {
  if (!std::isfinite(fromX) || !std::isfinite(fromY) || !std::isfinite(toX) || !std::isfinite(toY))
    return refuse("reaching needs two points of finite numbers");
  Result<> r = done(editor_.reachWithGroups(instanceId, {fromX, fromY}, {toX, toY}, editor_.groupChainLength(), currentFrame()));
  if (r) setCameraView(true);
  return r;
}

Result<> Studio::setGroupChainLength(double groups) {
  if (!(groups >= 0 && groups <= double(kMaxIkChainLength) && groups == std::floor(groups)))
    return refuse("the chain length is a whole number of groups, 0 (up to the root) to " + std::to_string(kMaxIkChainLength));
  editor_.setGroupChainLength(std::size_t(groups));
  touch();
  return {};
}

Result<> Studio::setGroupAngle(const std::string& instanceId, const std::string& groupId, double degrees) {
  if (!std::isfinite(degrees)) return refuse("a group's turn needs a number of degrees");
  Result<> r = done(editor_.keyGroupAngles(instanceId, GroupAngles{{groupId, degrees}}, currentFrame()));
  // The hierarchy is posed in the camera's picture: show it there.
  if (r) setCameraView(true);
  return r;
}

std::string Studio::hierarchyInstance(const std::string& modelId) const {
  const Scene& scene = document().scene;
  if (const Instance* shown = findInstance(scene, timelineInstance()); shown && shown->modelId == modelId)
    return shown->id;
  for (const Instance& i : scene.instances)
    if (i.modelId == modelId) return i.id;
  return {};
}

Result<> Studio::setDeformSettings(double cellsX, double cellsY, double segments, bool local, double reach) {
  if (!wholeNumber(cellsX, 1e6) || !wholeNumber(cellsY, 1e6) || !wholeNumber(segments, 1e6))
    return refuse("the cells and segments are whole numbers");
  DeformSettings s;
  s.cellsX = int(cellsX);
  s.cellsY = int(cellsY);
  s.segments = int(segments);
  s.local = local;
  s.reach = reach;
  return done(editor_.setDeformSettings(s));
}

void Studio::clearDeformSource() {
  editor_.clearDeformSource();
  touch();
}

}  // namespace ink
