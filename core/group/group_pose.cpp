#include "core/group/group_pose.hpp"
// Placeholder until the owner's implementation lands: the rest pose.
namespace ink {
void poseDrawing(std::vector<Stroke>&, const std::vector<PointGroup>&, const GroupAngles&) {}
}  // namespace ink
