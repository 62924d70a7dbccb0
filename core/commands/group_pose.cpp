#include "core/commands/group_pose.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/anim/projection.hpp"
#include "core/anim/scene_at_frame.hpp"
#include "core/anim/track_edit.hpp"
#include "core/commands/pose_edits.hpp"
#include "core/commands/scene_edits.hpp"
#include "core/group/group_limits.hpp"
#include "core/group/group_property.hpp"
#include "core/group/group_reach.hpp"
#include "core/model/inbetween.hpp"

namespace ink {

namespace {

constexpr double kMaxGroupDegrees = 1e6;  // the file's range for angles (io kDegrees)

// Scene px -> model px: the placement undone (a similarity, never degenerate: scale > 0).
Vec2 unplace(const DrawingTransform& t, Vec2 p) {
  const Vec2 q = p - t.origin;
  const double n = t.c * t.c + t.s * t.s;
  return Vec2{t.c * q.x + t.s * q.y, -t.s * q.x + t.c * q.y} / n;
}

std::optional<std::size_t> indexOf(const std::vector<PointGroup>& groups, const std::string& id) {
  for (std::size_t g = 0; g < groups.size(); ++g)
    if (groups[g].id == id) return g;
  return std::nullopt;
}

}  // namespace

Result<GroupPoseView> groupPoseViewAt(const Document& doc, const std::string& instanceId, double frame) {
  const DocumentModel* m = modelOfInstance(doc, instanceId);
  if (!m || !std::isfinite(frame)) return refuse("no instance " + instanceId + " with a model to turn");
  if (m->groups.empty()) return refuse("the model has no groups: save groups of its points first (Group tool)");
  if (!m->skeleton.empty())
    return refuse("this model's parts are carried by bones: pose the bones, or turn its groups in Hierarchy");
  const Scene scene = sceneAtFrame(doc.scene, doc.timeline, frame);
  const Instance* in = findInstance(scene, instanceId);
  if (!in) return refuse("no instance " + instanceId);
  const ProjectedPoint origin = project(cameraView(scene.camera), in->position);
  if (!origin.inFront) return refuse("the instance is behind the camera");
  const ViewAngles seen = viewAngles(*in, scene.camera);
  GroupPoseView v;
  v.model = m;
  v.instanceId = instanceId;
  groupAnglesOf(in->values, v.angles);
  v.place = drawingTransform(Placement{origin.picture, origin.scale, seen.roll, origin.depth});
  v.rest = inbetween(*m, instanceCoords(m->channels, *in, seen));
  v.holders = pointHolders(v.rest, m->groups);
  v.world = groupMotions(m->groups, v.angles);
  return v;
}

std::optional<GroupGrab> grabGroupPoint(const GroupPoseView& v, Vec2 scene, double reach) {
  std::optional<GroupGrab> best;
  double nearest = std::isfinite(reach) ? reach : 0;
  for (std::size_t c = 0; c < v.rest.size(); ++c) {
    const std::vector<Vec2>& points = v.rest[c].path.points;
    for (std::size_t i = 0; i < v.holders[c].size() && i < points.size(); ++i) {
      const int g = v.holders[c][i];
      if (g < 0) continue;
      const Vec2 shown = v.place(v.world[std::size_t(g)].apply(points[i]));
      const double d = glm::distance(shown, scene);
      if (d <= nearest) nearest = d, best = GroupGrab{std::size_t(g), points[i], shown};
    }
  }
  return best;
}

Result<GroupAngles> reachGroupsTo(const GroupPoseView& v, const GroupGrab& grab, std::size_t chainLength,
                                  Vec2 target) {
  if (!std::isfinite(target.x) || !std::isfinite(target.y)) return refuse("the target is not a point");
  const std::vector<PointGroup>& groups = v.model->groups;
  const std::vector<std::size_t> chain = groupChainEndingAt(groups, grab.group, chainLength);
  GroupAngles angles = v.angles;
  Result<GroupReach> r = reachWithGroups(groups, angles, chain, grab.restPoint, unplace(v.place, target));
  if (!r) return r.refusal();
  GroupAngles out;
  for (std::size_t g : chain)
    for (const auto& [id, degrees] : angles)
      if (id == groups[g].id) out.emplace_back(id, degrees);
  return out;
}

std::vector<Vec2> shownAnchors(const GroupPoseView& v) {
  const std::vector<PointGroup>& groups = v.model->groups;
  const std::vector<int> parent = groupParents(groups);
  std::vector<Vec2> out;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const GroupMotion carry = parent[g] >= 0 ? v.world[std::size_t(parent[g])] : GroupMotion{};
    out.push_back(v.place(carry.apply(groups[g].anchor)));
  }
  return out;
}

EditPlan planGroupKeys(const Document& doc, const std::string& instanceId, const GroupAngles& angles, double frame,
                       const char* label) {
  if (!findInstance(doc.scene, instanceId)) return refuse("no instance " + instanceId);
  const DocumentModel* m = modelOfInstance(doc, instanceId);
  if (!m) return refuse("instance " + instanceId + " has no model");
  if (!std::isfinite(frame) || frame < 0) return refuse("a key needs a frame >= 0");
  if (angles.empty()) return refuse("no group's angle to key");
  Timeline tl = doc.timeline;
  for (const auto& [groupId, degrees] : angles) {
    auto g = indexOf(m->groups, groupId);
    if (!g) return refuse("no group " + groupId + " in this model");
    if (!std::isfinite(degrees)) return refuse("a group's turn needs a number of degrees");
    if (std::abs(degrees) > kMaxGroupDegrees) return refuse("a group's turn lies within +-1000000 degrees (the file's range)");
    const TrackTarget target{instanceId, groupProperty(groupId)};
    auto t = std::find_if(tl.tracks.begin(), tl.tracks.end(), [&](const Track& tr) { return tr.target == target; });
    if (t == tl.tracks.end()) t = tl.tracks.insert(tl.tracks.end(), Track{target, {}});
    Key key;
    key.frame = frame;
    key.interpolation = KeyInterpolation::Linear;
    // Turning again at a key keeps how that key eases (its interpolation and TCB values).
    for (const Key& was : t->keys)
      if (was.frame == frame) key = was;
    key.value = limitedAngle(m->groups[*g].limits, degrees);
    setKey(*t, key);
  }
  return planTimeline(doc, std::move(tl), label);
}

}  // namespace ink
