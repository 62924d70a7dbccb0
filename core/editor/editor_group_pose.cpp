// The Editor's posing of a group hierarchy (level 3) per instance: keys of its angles within
// the groups' joint limits, inverse kinematics in one call (what a Pose-tool drag does), and
// the chain length a drag turns.
#include <algorithm>

#include "core/commands/group_pose.hpp"
#include "core/editor/editor.hpp"
#include "core/editor/editor_state.hpp"
#include "core/editor/group_pose_drag.hpp"

namespace ink {

Result<> Editor::keyGroupAngles(const std::string& instanceId, const GroupAngles& angles, double frame) {
  return s_->commitPlan(planGroupKeys(s_->ctx.doc, instanceId, angles, frame, "Turn group")).withoutValue();
}

Result<> Editor::reachWithGroups(const std::string& instanceId, Vec2 from, Vec2 to, std::size_t chainLength,
                                 double frame) {
  Result<GroupPoseView> view = groupPoseViewAt(s_->ctx.doc, instanceId, frame);
  if (!view) return view.refusal();
  std::optional<GroupGrab> grab = grabGroupPoint(view.value(), from, s_->ctx.cssToScene(kGroupPointReachCss));
  if (!grab) return refuse("no point of a group is drawn there");
  Result<GroupAngles> angles = reachGroupsTo(view.value(), *grab, chainLength, to);
  if (!angles) return angles.refusal();
  return s_->commitPlan(planGroupKeys(s_->ctx.doc, instanceId, angles.value(), frame, "Reach with groups")).withoutValue();
}

void Editor::setGroupChainLength(std::size_t groups) {
  s_->skel.groupChainLength = std::min<std::size_t>(groups, kMaxIkChainLength);
}
std::size_t Editor::groupChainLength() const { return s_->skel.groupChainLength; }

}  // namespace ink
